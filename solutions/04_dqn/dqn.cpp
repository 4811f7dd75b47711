// Chapter 04 solutions: the TD target (exercise 4.1), the linear schedule (exercise 4.2), and the
// DQN gradient step built on them.
#include "04_dqn/dqn.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/error.hpp"  // rl::exercise_not_implemented, used by the generated exercise stubs
#include "nn/loss.hpp"
#include "nn/params.hpp"

namespace ch04 {

void td_target(const Matrix& rewards, const Matrix& terminated, [[maybe_unused]] const Matrix& truncated,
               const Matrix& next_q_target, const Matrix* next_q_online, double gamma, Matrix& y) {
  const Eigen::Index batch = rewards.cols();
  y.resize(1, batch);
  const auto g = static_cast<float>(gamma);
  // EXERCISE 4.1 BEGIN: the TD target with the terminal mask, eq. (4.1)
  // HINT: for each column j: the bootstrap value is max over rows of next_q_target.col(j), or, with
  // HINT: Double DQN, next_q_target(a*, j) where a* = argmax of next_q_online->col(j).
  // HINT: y(0, j) = rewards(0, j) + g * (1 - terminated(0, j)) * bootstrap. Truncated transitions bootstrap.
  for (Eigen::Index j = 0; j < batch; ++j) {
    float bootstrap = 0.0f;
    if (next_q_online) {
      Eigen::Index best = 0;
      next_q_online->col(j).maxCoeff(&best);
      bootstrap = next_q_target(best, j);
    } else {
      bootstrap = next_q_target.col(j).maxCoeff();
    }
    y(0, j) = rewards(0, j) + g * (1.0f - terminated(0, j)) * bootstrap;
  }
  // EXERCISE 4.1 END
}

double linear_schedule(double start, double end, std::int64_t duration, std::int64_t t) {
  // EXERCISE 4.2 BEGIN: the linear exploration schedule, eq. (4.2)
  // HINT: the fraction done is t / duration, capped at 1 (and duration <= 0 means done at once).
  const double fraction = duration <= 0 ? 1.0 : std::min(1.0, static_cast<double>(t) / static_cast<double>(duration));
  return start + fraction * (end - start);
  // EXERCISE 4.2 END
}

Dqn::Dqn(int obs_dim, int actions, const DqnConfig& config, rl::Rng& init_rng)
    : config_(config),
      q_({obs_dim, config.hidden1, config.hidden2, actions}),
      q_target_(q_),
      adam_(q_.parameters().size(), {.learning_rate = config.learning_rate}) {
  q_.init_pytorch(init_rng);
  rl::nn::hard_copy(q_target_, q_);  // Algorithm 2, line 3: phi_- = phi
}

void Dqn::greedy(const Matrix& obs, std::vector<int>& actions) {
  const auto q = q_.forward(obs);  // (A x N)
  actions.resize(obs.cols());
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    Eigen::Index best = 0;
    q.col(j).maxCoeff(&best);
    actions[j] = static_cast<int>(best);
  }
}

float Dqn::train(const rl::Batch& batch, const Matrix* weights, Matrix& td_errors) {
  const Eigen::Index b = batch.obs.cols();
  // The target: Q_target (and Q, for Double DQN) on s'. Computed first: the forward on s below is
  // the one whose activations the backward pass uses.
  next_q_target_ = q_target_.forward(batch.next_obs);
  if (config_.double_dqn) next_q_online_ = q_.forward(batch.next_obs);
  td_target(batch.rewards, batch.terminated, batch.truncated, next_q_target_,
            config_.double_dqn ? &next_q_online_ : nullptr, config_.gamma, y_);

  // Q(s, a) for the actions taken, and the loss's gradient on those entries only.
  const auto q_all = q_.forward(batch.obs);  // (A x B)
  q_sa_.resize(1, b);
  for (Eigen::Index j = 0; j < b; ++j) q_sa_(0, j) = q_all(static_cast<Eigen::Index>(batch.actions(0, j)), j);
  grad_.resize(1, b);
  rl::nn::MatrixMap grad(grad_.data(), 1, b);
  // The reported loss is unweighted; with prioritized replay the gradient is that of mean_j w_j l_j.
  const float loss = config_.loss == "mse" ? rl::nn::mse_loss(q_sa_, y_, grad) : rl::nn::huber_loss(q_sa_, y_, grad);
  if (weights) grad.array() *= weights->array();
  dq_.setZero(q_all.rows(), b);
  for (Eigen::Index j = 0; j < b; ++j) dq_(static_cast<Eigen::Index>(batch.actions(0, j)), j) = grad(0, j);
  q_.zero_grad();
  q_.backward(dq_);
  adam_.step(q_.parameters(), q_.gradients());

  td_errors = q_sa_ - y_;
  ++gradient_steps_;
  if (gradient_steps_ % config_.target_network_frequency == 0) rl::nn::hard_copy(q_target_, q_);  // line 10
  return loss;
}

}  // namespace ch04
