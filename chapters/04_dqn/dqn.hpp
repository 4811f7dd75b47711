// Chapter 04: Deep Q-Networks (the paper's Algorithm 2) with a target network, Double DQN as an
// option, and proportional prioritized replay (Schaul et al. 2015). The functions a learner writes
// live in solutions/04_dqn/ (exercises 4.1-4.4); equations refer to chapters/04_dqn/README.md.
#pragma once

#include <cstdint>

#include "nn/adam.hpp"
#include "nn/mlp.hpp"
#include "rl/replay_buffer.hpp"

namespace ch04 {

using rl::nn::Matrix;

// Eq. (4.1), the TD target of a batch: y = r + gamma (1 - terminated) max_a Q_target(s', a).
// With Double DQN (next_q_online != nullptr) the action is chosen by the online network and valued
// by the target network: y = r + gamma (1 - terminated) Q_target(s', argmax_a Q_online(s', a)).
// NOTE: only `terminated` stops the bootstrap; a time-limit end (`truncated`, given for that
// lesson) bootstraps.
// rewards, terminated, truncated: (1 x B); next_q_target, next_q_online: (A x B); y: (1 x B).   Exercise 4.1.
void td_target(const Matrix& rewards, const Matrix& terminated, const Matrix& truncated, const Matrix& next_q_target,
               const Matrix* next_q_online, double gamma, Matrix& y);

// Eq. (4.2), a linear schedule: start at t = 0, end at t >= duration, linear between. Exercise 4.2.
double linear_schedule(double start, double end, std::int64_t duration, std::int64_t t);

// DQN's settings. Each one's doc is its --help text, where chapters/04_dqn/main.cpp registers it;
// hidden1 and hidden2 have no flag.
struct DqnConfig {
  int hidden1 = 120, hidden2 = 84;  // the Q-network's two hidden layers (CleanRL's)
  double learning_rate = 2.5e-4;
  double gamma = 0.99;
  int target_network_frequency = 500;
  bool double_dqn = false;
  std::string loss = "huber";
};

// The online network Q, its target Q_target, and Adam; one gradient step at a time.
class Dqn {
 public:
  Dqn(int obs_dim, int actions, const DqnConfig& config, rl::Rng& init_rng);

  // argmax_a Q(obs, a) for each column of obs (obs_dim x N); ties to the lowest action.
  void greedy(const Matrix& obs, std::vector<int>& actions);
  // One gradient step on `batch` (Algorithm 2, line 8). `weights` (1 x B) are importance-sampling
  // weights (prioritized replay) or nullptr. Writes the TD errors Q(s, a) - y into td_errors (1 x B),
  // and copies Q into Q_target after every target_network_frequency-th step. Returns the loss.
  float train(const rl::Batch& batch, const Matrix* weights, Matrix& td_errors);

  std::int64_t gradient_steps() const { return gradient_steps_; }
  float last_q_mean() const { return q_sa_.size() ? q_sa_.mean() : 0.0f; }  // mean Q(s, a) of the last batch
  rl::nn::Mlp& q() { return q_; }
  rl::nn::Mlp& q_target() { return q_target_; }
  rl::nn::Adam& adam() { return adam_; }

 private:
  DqnConfig config_;
  rl::nn::Mlp q_, q_target_;
  rl::nn::Adam adam_;
  std::int64_t gradient_steps_ = 0;
  Matrix next_q_target_, next_q_online_, y_, q_sa_, grad_, dq_;
};

}  // namespace ch04
