// DDPG's command-line settings (TD3 registers them too) and DDPG's presets (docs/interfaces.md,
// "Presets"). The loop's settings are registered beside LoopConfig, by add_loop_settings.
#pragma once

#include <string>
#include <vector>

#include "06_ddpg/ddpg.hpp"
#include "io/cli.hpp"

namespace ch06 {

inline void add_ddpg_settings(rl::Cli& cli, DdpgConfig& c) {
  cli.setting("--hidden", c.hidden, "hidden layer sizes of actor and critics")->check(rl::in_range(1, 65536));
  cli.setting("--action-layer", c.action_layer,
              "critic layer the action enters: 0 input (TD3), 1 second (original DDPG)")
      ->check(rl::in_range(0, 1));
  cli.setting("--init", c.init,
              "initialisation: pytorch, every layer U(+-1/sqrt(fan_in)); ddpg, the same but the final layers U(+-3e-3)")
      ->check(rl::one_of({"pytorch", "ddpg"}));
  cli.setting("--actor-learning-rate", c.actor_learning_rate, "actor's Adam learning rate")
      ->check(rl::in_range(0, 1, rl::kOpenLow));
  cli.setting("--critic-learning-rate", c.critic_learning_rate, "critics' Adam learning rate")
      ->check(rl::in_range(0, 1, rl::kOpenLow));
  cli.setting("--critic-weight-decay", c.critic_weight_decay, "L2 penalty on the critics (original DDPG: 1e-2)")
      ->check(rl::in_range(0, 1));
  cli.setting("--gamma", c.gamma, "discount factor")->check(rl::in_range(0, 1, rl::kOpenHigh));
  cli.setting("--tau", c.tau, "Polyak rate of the targets")->check(rl::in_range(0, 1));
  cli.flag_setting("--actor-through-target-critic", c.actor_through_target_critic,
                   "the paper's literal actor gradient through the target critic, grad Q_phi-(s, pi(s)) (errata 11); "
                   "default: the online critic");
}

// ch06_ddpg's presets: every one starts with 10,000 uniform random steps and the first update
// after them.
inline std::vector<rl::Preset> ddpg_presets() {
  return {
      {"our-ddpg", "sfujim/TD3's OurDDPG.py: TD3's networks and settings, without its three changes",
       {{"hidden", {256, 256}}, {"actor_learning_rate", 3e-4}, {"critic_learning_rate", 3e-4}, {"batch_size", 256},
        {"random_steps", 10000}, {"learning_starts", 10000}}},
      {"ddpg-2018", "the TD3 paper's Our DDPG: 400-300, lr 1e-3, batch 100",
       {{"hidden", {400, 300}}, {"actor_learning_rate", 1e-3}, {"critic_learning_rate", 1e-3}, {"batch_size", 100},
        {"random_steps", 10000}, {"learning_starts", 10000}}},
      {"ddpg-original", "Lillicrap et al. 2015, Section 7 (docs/reference/algorithms.md 4.2)",
       {{"hidden", {400, 300}}, {"action_layer", 1}, {"init", "ddpg"}, {"actor_learning_rate", 1e-4},
        {"critic_learning_rate", 1e-3}, {"critic_weight_decay", 1e-2}, {"tau", 0.001}, {"batch_size", 64},
        {"exploration", "ou"}, {"random_steps", 10000}, {"learning_starts", 10000}}},
  };
}

}  // namespace ch06
