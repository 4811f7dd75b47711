// DDPG (Lillicrap et al. 2015; the paper's Algorithm 4): a deterministic actor pi_theta, a critic
// Q_phi, and their targets, updated by Polyak averaging after every gradient step (Agent::train).
//   critic: minimise (1/B) sum (Q_phi(s, a) - y)^2,                                         (6.2)
//           y = r + gamma (1 - terminated) Q_phi-(s', pi_theta-(s'))                         (6.1)
//   actor:  maximise (1/B) sum Q_phi(s, pi_theta(s)), through the critic's action gradient  (6.3)
//   targets: phi- <- tau phi + (1 - tau) phi-,  theta- <- tau theta + (1 - tau) theta-      (6.4)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "06_ddpg/actor_critic.hpp"
#include "06_ddpg/agent.hpp"
#include "random/rng.hpp"

namespace ch06 {

// DDPG's settings (sfujim/TD3's defaults). Each one's documentation is its --help text, in
// add_ddpg_settings (06_ddpg/settings.hpp): one doc per setting.
struct DdpgConfig {
  std::vector<int> hidden = {256, 256};
  int action_layer = 0;
  std::string init = "pytorch";
  double actor_learning_rate = 3e-4;
  double critic_learning_rate = 3e-4;
  double critic_weight_decay = 0.0;
  double gamma = 0.99;
  double tau = 0.005;
  bool actor_through_target_critic = false;
};

// eq. (6.1): y = r + gamma (1 - terminated) next_q, column by column; all (1 x B). `truncated` is
// given for the lesson: a time-limit end bootstraps. Exercise 6.1.
void ddpg_target(const Matrix& rewards, const Matrix& terminated, const Matrix& truncated,
                 const rl::nn::ConstRef& next_q, double gamma, Matrix& y);

class Ddpg final : public Agent {
 public:
  Ddpg(int obs_dim, int act_dim, const DdpgConfig& config, rl::Rng& init_rng);
  rl::nn::Mlp& actor() override { return actor_; }
  rl::nn::Mlp& actor_target() override { return actor_target_; }
  Critic& critic() { return critic_; }
  Critic& critic_target() { return critic_target_; }
  TrainStats critic_step(const rl::Batch& batch) override;
  bool actor_step_due() const override { return true; }
  // Errata 11: the paper's text names the target critic; sfujim/TD3 climbs the online one.
  Critic& actor_critic() override { return config_.actor_through_target_critic ? critic_target_ : critic_; }
  ActorOptimizer& actor_optimizer() override { return actor_opt_; }
  std::span<const CriticPair> critics() override { return {&pair_, 1}; }
  float tau() const override { return static_cast<float>(config_.tau); }
  std::int64_t iterations() const override { return iterations_; }
  void checkpoint(rl::CheckpointState& state) override;

 private:
  DdpgConfig config_;
  rl::nn::Mlp actor_, actor_target_;
  Critic critic_, critic_target_;
  CriticPair pair_{&critic_, &critic_target_};
  ActorOptimizer actor_opt_;
  CriticOptimizer critic_opt_;
  Matrix y_;
  std::int64_t iterations_ = 0;
};

// The agent for `task`, seeded as every chapter seeds it: its parameters from the run's stream
// "init". The sizes come from the task. One place for the stream's name: every program that runs
// DDPG builds the same agent from the same seed.
std::unique_ptr<Ddpg> make_ddpg(const std::string& task, const DdpgConfig& config, std::uint64_t seed);

// An actor: obs -> hidden (ReLU) -> act (tanh), initialised as `init` says. Shared with TD3.
rl::nn::Mlp make_actor(int obs_dim, int act_dim, const std::vector<int>& hidden, const std::string& init, rl::Rng& rng);
void init_critic(Critic& critic, const std::string& init, rl::Rng& rng);
// Adam's settings with a learning rate and an L2 weight decay (the rest PyTorch's defaults). Shared with TD3.
rl::nn::AdamConfig adam_config(double learning_rate, double weight_decay = 0.0);
// The networks of a critic in a checkpoint.
void checkpoint_critic(rl::CheckpointState& state, Critic& critic, CriticOptimizer* opt, const std::string& prefix);

}  // namespace ch06
