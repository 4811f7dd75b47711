// The command-line settings of the actor-critic chapters: DDPG's (shared by TD3), and the
// registration of a preset flag.
#pragma once

#include <string>
#include <vector>

#include "06_ddpg/ddpg.hpp"
#include "io/cli.hpp"

namespace ch06 {

inline void add_ddpg_settings(rl::Cli& cli, DdpgConfig& c) {
  cli.setting("--hidden", c.hidden, "hidden layer sizes of actor and critics")->check(rl::in_range(1, 65536));
  cli.setting("--action-layer", c.action_layer, "critic layer the action enters: 0 input (TD3), 1 second (original DDPG)")
      ->check(rl::in_range(0, 1));
  cli.setting("--init", c.init, "initialisation")->check(rl::one_of({"pytorch", "ddpg"}));
  cli.setting("--actor-learning-rate", c.actor_learning_rate, "actor's Adam learning rate")
      ->check(rl::in_range(0, 1, rl::kOpenLow));
  cli.setting("--critic-learning-rate", c.critic_learning_rate, "critics' Adam learning rate")
      ->check(rl::in_range(0, 1, rl::kOpenLow));
  cli.setting("--critic-weight-decay", c.critic_weight_decay, "L2 penalty on the critics (original DDPG: 1e-2)")
      ->check(rl::in_range(0, 1));
  cli.setting("--gamma", c.gamma, "discount factor")->check(rl::in_range(0, 1, rl::kOpenHigh));
  cli.setting("--tau", c.tau, "Polyak rate of the targets")->check(rl::in_range(0, 1));
  cli.flag_setting("--actor-through-target-critic", c.actor_through_target_critic,
                   "the paper's literal actor gradient through the target critic (errata 11); default: the online critic");
}

}  // namespace ch06
