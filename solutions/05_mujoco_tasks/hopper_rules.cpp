// Hopper's reward and termination (chapter 05, eqs. (5.1)-(5.2); gym v0.21 hopper.py).
#include "05_mujoco_tasks/hopper_rules.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ch05 {

rl::RewardTerms hopper_reward(double x_before, double x_after, double dt, std::span<const double> action) {
  rl::RewardTerms terms;
  // EXERCISE 5.1 BEGIN: Hopper's reward, eq. (5.1)
  // HINT: three terms: forward = (x_after - x_before) / dt, healthy = kHopperHealthyReward, and
  // HINT: control = -kHopperControlCost * (sum of the squared action entries, unclipped).
  terms.forward = (x_after - x_before) / dt;
  terms.healthy = kHopperHealthyReward;  // paid on every step, the one that falls included
  double sum_sq = 0;
  for (double a : action) sum_sq += a * a;
  terms.control = -kHopperControlCost * sum_sq;
  // EXERCISE 5.1 END
  return terms;
}

bool hopper_terminated(std::span<const double> qpos, std::span<const double> qvel) {
  // EXERCISE 5.2 BEGIN: Hopper's termination, eq. (5.2)
  // HINT: healthy = every entry of (qpos, qvel) finite, every entry but qpos[0] and qpos[1] with
  // HINT: |value| < 100, height qpos[1] > 0.7 and |angle qpos[2]| < 0.2. Return !healthy.
  // HINT: write the comparisons so that a NaN makes the state unhealthy (NaN < 100 is false).
  // s = (qpos, qvel); v2 checks s[2:], that is every entry but rootx and rootz.
  bool healthy = true;
  for (std::size_t i = 0; i < qpos.size(); ++i) {
    if (!std::isfinite(qpos[i])) healthy = false;
    if (i >= 2 && !(std::abs(qpos[i]) < 100)) healthy = false;
  }
  for (double v : qvel) {
    if (!std::isfinite(v) || !(std::abs(v) < 100)) healthy = false;
  }
  const double height = qpos[1], angle = qpos[2];
  healthy = healthy && height > 0.7 && std::abs(angle) < 0.2;
  return !healthy;
  // EXERCISE 5.2 END
}

}  // namespace ch05
