// TD3's command-line settings on top of DDPG's (shared by chapters 07 and 09).
#pragma once

#include "06_ddpg/settings.hpp"
#include "06_ddpg/train_loop.hpp"
#include "07_td3/td3.hpp"

namespace ch07 {

inline void add_td3_settings(rl::Cli& cli, Td3Config& td3) {
  ch06::add_ddpg_settings(cli, td3.base);
  cli.setting("--policy-noise", td3.policy_noise, "sigma of the target smoothing noise (7.1), in [-1, 1] action units")
      ->check(rl::in_range(0, 10));
  cli.setting("--noise-clip", td3.noise_clip, "c of (7.1): the smoothing noise is clipped to [-c, c]")
      ->check(rl::in_range(0, 10));
  cli.setting("--policy-frequency", td3.policy_frequency, "d of (7.3): critic steps per actor step")
      ->check(rl::in_range(1, 1000));
  cli.choice(
      "--target-noise", td3.target_noise, {{"gaussian", TargetNoise::kGaussian}, {"beta", TargetNoise::kBeta}},
      "smoothing noise: gaussian, clip(N(0, sigma^2), -c, c) (TD3); or beta, (2 Beta(4,4) - 1) c (the C-TD3 code)");
}

// The td3-2018 settings: the TD3 paper's and the Conservative TD3 authors' (400-300, lr 1e-3,
// batch 100), 10,000 uniform random steps, the first gradient step after 1,000. Its exploration
// and smoothing noise, in [-1, 1] units, match the C-TD3 code, not the TD3 paper's: that code
// (sfujim/TD3 bc98e62) adds them in action units, so on InvertedPendulum (max action 3) its noise
// is 3x smaller.
inline nlohmann::json td3_2018_settings() {
  return {{"hidden", {400, 300}}, {"actor_learning_rate", 1e-3}, {"critic_learning_rate", 1e-3},
          {"batch_size", 100},    {"random_steps", 10000},       {"learning_starts", 1000}};
}

// ch07_td3's presets.
inline std::vector<rl::Preset> td3_presets() {
  return {
      {"td3-current", "sfujim/TD3 today, docs/reference/algorithms.md 2.1",
       {{"hidden", {256, 256}}, {"actor_learning_rate", 3e-4}, {"critic_learning_rate", 3e-4}, {"batch_size", 256},
        {"random_steps", 10000}, {"learning_starts", 10000}}},
      {"td3-2018", "the TD3 paper and the C-TD3 code, docs/reference/algorithms.md 2.2 and 3.1", td3_2018_settings()},
  };
}

}  // namespace ch07
