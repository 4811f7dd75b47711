// Hopper's reward and termination, the exercises of chapter 05 (README.md, eqs. (5.1)-(5.2)).
// The Hopper task (common/tasks/hopper.cpp) calls these two functions after every step.
#pragma once

#include <span>

#include "tasks/mujoco_task.hpp"

namespace ch05 {

// Hopper-v2's alive bonus and control cost weight.
inline constexpr double kHopperHealthyReward = 1.0;
inline constexpr double kHopperControlCost = 1e-3;

// eq. (5.1): the reward terms of one step. x_before and x_after are the torso's x position
// (qpos[0]) before and after the step, dt the step's duration, action the action as given
// (unclipped). Fills forward, healthy and control; the other terms stay 0.
rl::RewardTerms hopper_reward(double x_before, double x_after, double dt, std::span<const double> action);

// eq. (5.2): whether the hopper has fallen, from the state after the step. qpos has 6 entries
// (rootx, rootz, rooty, thigh, leg, foot), qvel 6 (their velocities, unclipped).
bool hopper_terminated(std::span<const double> qpos, std::span<const double> qvel);

}  // namespace ch05
