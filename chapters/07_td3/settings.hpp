// TD3's command-line settings on top of DDPG's (shared by chapters 07 and 09).
#pragma once

#include "06_ddpg/settings.hpp"
#include "06_ddpg/train_loop.hpp"
#include "07_td3/td3.hpp"

namespace ch07 {

inline void add_td3_settings(rl::Cli& cli, Td3Config& td3) {
  ch06::add_ddpg_settings(cli, td3.base);
  cli.setting("--policy-noise", td3.policy_noise, "sigma of the target smoothing noise")->check(rl::in_range(0, 10));
  cli.setting("--noise-clip", td3.noise_clip, "the smoothing noise is clipped to +-noise_clip")->check(rl::in_range(0, 10));
  cli.setting("--policy-frequency", td3.policy_frequency, "critic steps per actor step")->check(rl::in_range(1, 1000));
  cli.setting("--target-noise", td3.target_noise, "smoothing noise: gaussian (TD3) or beta (2 Beta(4,4) - 1) * noise_clip")
      ->check(rl::one_of({"gaussian", "beta"}));
}

// The td3-2018 settings: the TD3 paper's and the Conservative TD3 authors' (400-300, lr 1e-3,
// batch 100), 10,000 uniform random steps, the first gradient step after 1,000. Its exploration
// and smoothing noise, in [-1, 1] units, match the C-TD3 code, not the TD3 paper's: that code
// (sfujim/TD3 bc98e62) adds them in action units, so on InvertedPendulum (max action 3) its noise
// is 3x smaller.
inline void apply_td3_2018(Td3Config& td3, ch06::LoopConfig& loop) {
  td3.base.hidden = {400, 300};
  td3.base.actor_learning_rate = td3.base.critic_learning_rate = 1e-3;
  loop.batch_size = 100;
  loop.random_steps = 10000;
  loop.learning_starts = 1000;
}

}  // namespace ch07
