// TD3 (Fujimoto et al. 2018): DDPG (chapter 06) with three changes.
//   target policy smoothing: a' = clip(pi_theta-(s') + clip(eps, -c, c), -1, 1), eps ~ N(0, sigma^2)   (7.1)
//   clipped double Q:        y = r + gamma (1 - terminated) min(Q_phi1-(s', a'), Q_phi2-(s', a'))      (7.2)
//   delayed updates:         the actor and all targets change once every d critic steps               (7.3)
// Both critics regress onto the same y; the actor climbs Q_phi1 (chapter 06's actor_update). Td3
// implements the parts of chapter 06's Agent; Agent::train composes them as for DDPG.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "06_ddpg/ddpg.hpp"

namespace ch07 {

using ch06::Matrix;

// The target smoothing noise of (7.1): TD3's clipped Gaussian, or the C-TD3 code's scaled Beta(4, 4).
enum class TargetNoise { kGaussian, kBeta };

// TD3's settings on top of DDPG's. Each one's documentation is its --help text, in add_td3_settings
// (07_td3/settings.hpp): one doc per setting.
struct Td3Config {
  ch06::DdpgConfig base;
  double policy_noise = 0.2;
  double noise_clip = 0.5;
  int policy_frequency = 2;
  TargetNoise target_noise = TargetNoise::kGaussian;
};

// eq. (7.1): out = clip(target_action + clip(noise, -noise_clip, noise_clip), -1, 1); all (act x B).
// `noise` holds the raw draws (already scaled by sigma). Exercise 7.1.
void smoothed_target_action(const rl::nn::ConstRef& target_action, const rl::nn::ConstRef& noise, double noise_clip,
                            Matrix& out);

// eq. (7.2): y = r + gamma (1 - terminated) min(q1, q2); all (1 x B); a time-limit end
// (`truncated`) bootstraps. Exercise 7.2.
void clipped_double_q_target(const Matrix& rewards, const Matrix& terminated, const Matrix& truncated,
                             const rl::nn::ConstRef& q1, const rl::nn::ConstRef& q2, double gamma, Matrix& y);

// eq. (7.3): whether critic step number `iteration` (counted from 1) also updates the actor and
// the targets. Exercise 7.3.
bool policy_update_due(std::int64_t iteration, int policy_frequency);

class Td3 final : public ch06::Agent {
 public:
  Td3(int obs_dim, int act_dim, const Td3Config& config, rl::Rng& init_rng, rl::Rng noise_rng);
  rl::nn::Mlp& actor() override { return actor_; }
  rl::nn::Mlp& actor_target() override { return actor_target_; }
  ch06::Critic& critic(int i) { return i == 0 ? critic1_ : critic2_; }
  ch06::Critic& critic_target(int i) { return i == 0 ? critic1_target_ : critic2_target_; }
  // (7.1)-(7.2): the smoothed target action, one clipped double-Q target, both critics onto it. Exercise 7.4.
  ch06::TrainStats critic_step(const rl::Batch& batch) override;
  bool actor_step_due() const override { return policy_update_due(iterations_, config_.policy_frequency); }  // (7.3)
  ch06::Critic& actor_critic() override {
    return config_.base.actor_through_target_critic ? critic1_target_ : critic1_;
  }
  ch06::ActorOptimizer& actor_optimizer() override { return actor_opt_; }
  std::span<const ch06::CriticPair> critics() override { return pairs_; }
  float tau() const override { return static_cast<float>(config_.base.tau); }
  std::int64_t iterations() const override { return iterations_; }
  void checkpoint(rl::CheckpointState& state) override;

 private:
  void draw_target_noise(Eigen::Index rows, Eigen::Index cols);
  Td3Config config_;
  rl::nn::Mlp actor_, actor_target_;
  ch06::Critic critic1_, critic2_, critic1_target_, critic2_target_;
  std::array<ch06::CriticPair, 2> pairs_{{{&critic1_, &critic1_target_}, {&critic2_, &critic2_target_}}};
  ch06::ActorOptimizer actor_opt_;
  ch06::CriticOptimizer critic1_opt_, critic2_opt_;
  rl::Rng noise_rng_;  // the target smoothing noise
  Matrix noise_, next_a_, y_;
  std::int64_t iterations_ = 0;
};

// The agent for `task`, seeded as every chapter seeds it: parameters from the run's stream "init",
// target smoothing noise from "target_noise". Chapters 07 and 09 build the same agent from a seed.
std::unique_ptr<Td3> make_td3(const std::string& task, const Td3Config& config, std::uint64_t seed);

// One draw of Beta(a, b) for whole a, b >= 1: X / (X + Y) with X ~ Gamma(a), Y ~ Gamma(b), each
// a sum of exponentials. Exact, and our own stream (no <random> distribution).
double beta_integer(rl::Rng& rng, int a, int b);

}  // namespace ch07
