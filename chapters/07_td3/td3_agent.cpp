// The TD3 agent: twin critics, target smoothing, delayed actor and target updates (sfujim/TD3's train()).
#include <cmath>

#include "07_td3/td3.hpp"
#include "nn/params.hpp"
#include "tasks/mujoco_task.hpp"

namespace ch07 {

double beta_integer(rl::Rng& rng, int a, int b) {
  auto gamma = [&rng](int k) {
    double s = 0;
    for (int i = 0; i < k; ++i) s -= std::log1p(-rng.uniform());  // Exp(1): -log(1 - U), U in [0, 1)
    return s;
  };
  const double x = gamma(a), y = gamma(b);
  return x / (x + y);
}

Td3::Td3(int obs_dim, int act_dim, const Td3Config& config, rl::Rng& init_rng, rl::Rng noise_rng)
    : config_(config),
      actor_(ch06::make_actor(obs_dim, act_dim, config.base.hidden, config.base.init, init_rng)),
      actor_target_(actor_),
      critic1_(obs_dim, act_dim, config.base.hidden, config.base.action_layer),
      critic2_(critic1_),
      critic1_target_(critic1_),
      critic2_target_(critic1_),
      actor_opt_(actor_, ch06::adam_config(config.base.actor_learning_rate)),
      critic1_opt_(critic1_, ch06::adam_config(config.base.critic_learning_rate, config.base.critic_weight_decay)),
      critic2_opt_(critic2_, ch06::adam_config(config.base.critic_learning_rate, config.base.critic_weight_decay)),
      noise_rng_(noise_rng) {
  ch06::init_critic(critic1_, config.base.init, init_rng);
  ch06::init_critic(critic2_, config.base.init, init_rng);  // independent of critic 1
  rl::nn::hard_copy(actor_target_, actor_);
  ch06::hard_copy(critic1_target_, critic1_);
  ch06::hard_copy(critic2_target_, critic2_);
}

void Td3::draw_target_noise(Eigen::Index rows, Eigen::Index cols) {
  auto noise = rl::nn::columns(noise_, rows, cols);
  if (config_.target_noise == TargetNoise::kBeta) {
    // The C-TD3 authors' code: (2 Beta(4, 4) - 1) * noise_clip, bounded in (-c, c) (std c/3).
    for (Eigen::Index i = 0; i < noise.size(); ++i)
      noise(i) = static_cast<float>((2.0 * beta_integer(noise_rng_, 4, 4) - 1.0) * config_.noise_clip);
  } else {
    const double sigma = config_.policy_noise;
    for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = static_cast<float>(sigma * noise_rng_.normal());
  }
}

void Td3::checkpoint(rl::CheckpointState& state) {
  state.network(actor_, "actor.");
  state.adam(actor_opt_.adam, "actor.");
  state.network(actor_target_, "actor_target.");
  ch06::checkpoint_critic(state, critic1_, &critic1_opt_, "critic1.");
  ch06::checkpoint_critic(state, critic2_, &critic2_opt_, "critic2.");
  ch06::checkpoint_critic(state, critic1_target_, nullptr, "critic1_target.");
  ch06::checkpoint_critic(state, critic2_target_, nullptr, "critic2_target.");
  state.rng("td3.target_noise", noise_rng_);
  state.i64("td3.iterations", iterations_);
  state.retired("td3.actor_target_polyak");  // a switch of earlier builds' checkpoints (format 2), read and dropped
}

std::unique_ptr<Td3> make_td3(const std::string& task, const Td3Config& config, std::uint64_t seed) {
  const auto probe = rl::make_task(task);
  rl::Rng init_rng = rl::Rng::stream(seed, "init");
  return std::make_unique<Td3>(probe->obs_dim(), probe->act_dim(), config, init_rng,
                               rl::Rng::stream(seed, "target_noise"));
}

}  // namespace ch07
