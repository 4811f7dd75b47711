// DDPG's two lessons: the critic's target (exercise 6.1) and the actor's update through the
// critic's action gradient, the chain rule written out (exercise 6.2). Chapter 06, eqs. (6.1)-(6.3).
#include "06_ddpg/ddpg.hpp"

#include "core/error.hpp"

namespace ch06 {

void ddpg_target(const Matrix& rewards, const Matrix& terminated, const rl::nn::ConstRef& next_q, double gamma,
                 Matrix& y) {
  y.resize(1, rewards.cols());
  // EXERCISE 6.1 BEGIN: DDPG's critic target, eq. (6.1)
  // HINT: y = r + gamma * (1 - terminated) * next_q, element by element (use .array()).
  // HINT: a truncated transition has terminated = 0, so it bootstraps like any other.
  const float g = static_cast<float>(gamma);
  y = rewards.array() + g * (1.0f - terminated.array()) * next_q.array();
  // EXERCISE 6.1 END
}

float actor_update(rl::nn::Mlp& actor, rl::nn::Adam& adam, Critic& critic, const Matrix& s) {
  const Eigen::Index batch = s.cols();
  // EXERCISE 6.2 BEGIN: the actor update through the critic's action gradient, eq. (6.3)
  // HINT: loss = -(1/B) sum_j Q(s_j, pi(s_j)), so dLoss/dQ_j = -1/B for every column j.
  // HINT: a = actor.forward(s); q = critic.forward(s, a); da = critic.action_gradient(dq) gives
  // HINT: dLoss/da (act x B); then actor.zero_grad(), actor.backward(da), adam.step(...).
  // HINT: the critic's parameters must not change here: action_gradient leaves its gradients alone.
  const rl::nn::MatrixMap a = actor.forward(s);                    // (act x B), in [-1, 1]
  const rl::nn::MatrixMap q = critic.forward(s, a);                // (1 x B)
  const float loss = -q.mean();
  thread_local Matrix dq_buffer;  // NOTE: kept between calls, so a training step allocates nothing
  rl::nn::MatrixMap dq = rl::nn::columns(dq_buffer, 1, batch);
  dq.setConstant(-1.0f / static_cast<float>(batch));               // dLoss/dQ
  const rl::nn::ConstRef da = critic.action_gradient(dq);         // dLoss/da = dLoss/dQ * dQ/da
  actor.zero_grad();
  actor.backward(da);                                              // dLoss/dtheta = dLoss/da * da/dtheta
  adam.step(actor.parameters(), actor.gradients());
  return loss;
  // EXERCISE 6.2 END
}

}  // namespace ch06
