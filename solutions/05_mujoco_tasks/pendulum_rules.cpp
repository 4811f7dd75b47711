// InvertedDoublePendulum's reward and termination (chapter 05, eq. (5.7); gym v0.21
// inverted_double_pendulum.py).
#include "05_mujoco_tasks/pendulum_rules.hpp"

#include "core/error.hpp"

namespace ch05 {

StepRule double_pendulum_rule(double x, double y, double w1, double w2) {
  StepRule rule;
  // EXERCISE 5.3 BEGIN: InvertedDoublePendulum's reward and termination, eq. (5.7)
  // HINT: three terms: an alive bonus of 10; the tip's squared distance from (0, 2), the x part
  // HINT: weighted 0.01, as a cost; and the hinges' squared velocities, weighted 1e-3 and 5e-3, as a cost.
  // HINT: the episode ends when the tip is at height 1 or below (y <= 1), the height of one pole.
  rule.terms.healthy = 10.0;
  rule.terms.distance = -(0.01 * x * x + (y - 2) * (y - 2));
  rule.terms.velocity = -(1e-3 * w1 * w1 + 5e-3 * w2 * w2);
  rule.terminated = y <= 1;
  // EXERCISE 5.3 END
  return rule;
}

}  // namespace ch05
