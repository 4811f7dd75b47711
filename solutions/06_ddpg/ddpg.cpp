// DDPG's three lessons: the critic's target (exercise 6.1), the actor's update through the
// critic's action gradient, the chain rule written out (exercise 6.2), and one gradient step
// composed from its parts, in their order (exercise 6.3). Chapter 06, eqs. (6.1)-(6.4).
#include "06_ddpg/ddpg.hpp"

#include "core/error.hpp"
#include "nn/params.hpp"

namespace ch06 {

void ddpg_target(const Matrix& rewards, const Matrix& terminated, [[maybe_unused]] const Matrix& truncated,
                 const rl::nn::ConstRef& next_q, double gamma, Matrix& y) {
  y.resize(1, rewards.cols());
  // EXERCISE 6.1 BEGIN: DDPG's critic target, eq. (6.1)
  // HINT: y = r + gamma * (1 - terminated) * next_q, element by element (use .array()).
  // HINT: a truncated transition has terminated = 0, so it bootstraps like any other.
  const float g = static_cast<float>(gamma);
  y = rewards.array() + g * (1.0f - terminated.array()) * next_q.array();
  // EXERCISE 6.1 END
}

float actor_update(rl::nn::Mlp& actor, ActorOptimizer& opt, Critic& critic, const Matrix& s) {
  const Eigen::Index batch = s.cols();
  // EXERCISE 6.2 BEGIN: the actor update through the critic's action gradient, eq. (6.3)
  // HINT: loss = -(1/B) sum_j Q(s_j, pi(s_j)), so dLoss/dQ_j = -1/B for every column j.
  // HINT: a = actor.forward(s); q = critic.forward(s, a); da = critic.action_gradient(dq) gives
  // HINT: dLoss/da (act x B); then actor.zero_grad(), actor.backward(da), opt.adam.step(...).
  // HINT: opt.dq is yours to hold dLoss/dQ: rl::nn::columns(opt.dq, 1, batch) sizes it once.
  // HINT: the critic's parameters must not change here: action_gradient leaves its gradients alone.
  const rl::nn::MatrixMap a = actor.forward(s);                    // (act x B), in [-1, 1]
  const rl::nn::MatrixMap q = critic.forward(s, a);                // (1 x B)
  const float loss = -q.mean();
  rl::nn::MatrixMap dq = rl::nn::columns(opt.dq, 1, batch);        // opt's buffer: sized once, then reused
  dq.setConstant(-1.0f / static_cast<float>(batch));               // dLoss/dQ
  const rl::nn::ConstRef da = critic.action_gradient(dq);         // dLoss/da = dLoss/dQ * dQ/da
  actor.zero_grad();
  actor.backward(da);                                              // dLoss/dtheta = dLoss/da * da/dtheta
  opt.adam.step(actor.parameters(), actor.gradients());
  return loss;
  // EXERCISE 6.2 END
}

TrainStats Agent::train(const rl::Batch& b) {
  // EXERCISE 6.3 BEGIN: one gradient step from its parts, Algorithm 4 lines 8-10, eqs. (6.1)-(6.4)
  // HINT: the critic learns first, from the targets as they are; the actor then climbs the critic
  // HINT: as it is after its step; the targets follow last, so the next y comes from networks that
  // HINT: moved by tau.
  // HINT: critic_step(b) returns the stats with critic_loss and q_mean filled. TD3 skips the rest on
  // HINT: most steps: actor_step_due() says whether this is an actor step.
  // HINT: actor_step(b) returns the actor's loss (6.3); set stats.actor_updated. Then (6.4):
  // HINT: rl::nn::polyak_update(actor_target(), actor(), tau()) and update_critic_targets().
  TrainStats stats = critic_step(b);                      // (6.1)-(6.2); TD3: (7.1)-(7.2)
  if (!actor_step_due()) return stats;                    // TD3: (7.3)
  stats.actor_loss = actor_step(b);                       // (6.3)
  stats.actor_updated = true;
  rl::nn::polyak_update(actor_target(), actor(), tau());  // (6.4): the target actor,
  update_critic_targets();                                // then every target critic
  return stats;
  // EXERCISE 6.3 END
}

}  // namespace ch06
