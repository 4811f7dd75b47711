// InvertedDoublePendulum's reward and termination, exercise 5.3 of chapter 05 (README.md, eq. (5.7)).
// The task (common/tasks/inverted_double_pendulum.cpp) calls this function after every step.
#pragma once

#include "tasks/mujoco_task.hpp"

namespace ch05 {

struct StepRule {
  rl::RewardTerms terms;    // healthy, distance and velocity; the other terms stay 0
  bool terminated = false;  // the poles have fallen
};

// eq. (5.7): x and y are the horizontal and vertical position of the tip of the second pole (the
// site `tip`), w1 and w2 the velocities of the two hinges (qvel[1], qvel[2], unclipped).
StepRule double_pendulum_rule(double x, double y, double w1, double w2);

}  // namespace ch05
