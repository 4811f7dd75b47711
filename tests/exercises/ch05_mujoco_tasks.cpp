// Chapter 05's exercises: Hopper's reward (5.1) and termination (5.2), against values worked out
// by hand from gym v0.21 hopper.py (docs/reference/tasks.md 1.3), and inside the real task; and
// InvertedDoublePendulum's reward and termination (5.7), by hand and inside the real task.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "05_mujoco_tasks/hopper_rules.hpp"
#include "05_mujoco_tasks/pendulum_rules.hpp"

namespace {
const std::vector<double> kStanding = {0.0, 1.25, 0.0, 0.0, 0.0, 0.0};
const std::vector<double> kStill(6, 0.0);

bool terminated(std::vector<double> qpos, std::vector<double> qvel = kStill) {
  return ch05::hopper_terminated(qpos, qvel);
}
}  // namespace

TEST_SUITE("ch05") {
  TEST_CASE("5.1 Hopper's reward: forward progress, alive bonus, control cost") {
    const std::vector<double> action = {0.5, -1.0, 2.0};  // sum of squares 5.25, unclipped
    const rl::RewardTerms r = ch05::hopper_reward(1.0, 1.016, 0.008, action);
    CHECK(r.forward == doctest::Approx(2.0));       // 0.016 m in 0.008 s
    CHECK(r.healthy == 1.0);
    CHECK(r.control == doctest::Approx(-5.25e-3));  // -1e-3 * 5.25
    CHECK(r.contact == 0.0);
    CHECK(r.sum() == doctest::Approx(2.0 + 1.0 - 5.25e-3));
    const rl::RewardTerms back = ch05::hopper_reward(1.0, 0.992, 0.008, std::vector<double>(3, 0.0));
    CHECK(back.forward == doctest::Approx(-1.0));  // moving backwards costs
    CHECK(back.control == 0.0);
  }

  TEST_CASE("5.2 Hopper's termination: height, angle, |s[2:]| < 100, finiteness") {
    CHECK_FALSE(terminated(kStanding));
    auto q = kStanding;
    q[1] = 0.7;  // height must be > 0.7: exactly 0.7 has fallen
    CHECK(terminated(q));
    q[1] = 0.7001;
    CHECK_FALSE(terminated(q));
    q = kStanding;
    q[2] = 0.2;  // |angle| must be < 0.2
    CHECK(terminated(q));
    q[2] = -0.1999;
    CHECK_FALSE(terminated(q));
    q = kStanding;
    q[0] = 500;  // rootx is not part of s[2:]
    CHECK_FALSE(terminated(q));
    q = kStanding;
    q[4] = 100;  // a joint angle of 100 is out of range
    CHECK(terminated(q));
    auto v = kStill;
    v[0] = 150;  // qvel[0] is s[6], part of s[2:]
    CHECK(terminated(kStanding, v));
    v[0] = -99.9;
    CHECK_FALSE(terminated(kStanding, v));
    q = kStanding;
    q[0] = std::numeric_limits<double>::quiet_NaN();  // not finite, even in rootx
    CHECK(terminated(q));
    v = kStill;
    v[5] = std::numeric_limits<double>::infinity();
    CHECK(terminated(kStanding, v));
  }

  TEST_CASE("5.2 the Hopper task uses the rules: a fall ends the episode") {
    auto task = rl::make_task("Hopper");
    rl::Rng rng(2);
    task->reset(rng);
    const std::vector<double> push = {1.0, 1.0, 1.0};
    int steps = 0;
    while (!task->done() && steps < 1000) {
      task->step(std::span<const double>(push));
      ++steps;
    }
    CHECK(task->done());
    CHECK(steps < 1000);  // full torque on every joint topples the hopper long before the time limit
  }

  TEST_CASE("5.3 InvertedDoublePendulum's reward, by hand") {
    // Upright and still, the tip at (0, 2): only the alive bonus.
    const ch05::StepRule best = ch05::double_pendulum_rule(0.0, 2.0, 0.0, 0.0);
    CHECK_MESSAGE(best.terms.healthy == 10.0, "the alive bonus is 10 on every step");
    CHECK_MESSAGE(best.terms.distance == 0.0, "the tip at (0, 2) is at no distance from (0, 2)");
    CHECK_MESSAGE(best.terms.velocity == 0.0, "still hinges cost nothing");
    CHECK_MESSAGE(!best.terminated, "a tip at height 2 has not fallen");
    // x = 1, y = 1.5, w1 = 2, w2 = -1: distance -(0.01 * 1 + 0.5^2) = -0.26, velocity
    // -(1e-3 * 4 + 5e-3 * 1) = -0.009, reward 10 - 0.26 - 0.009 = 9.731.
    const ch05::StepRule r = ch05::double_pendulum_rule(1.0, 1.5, 2.0, -1.0);
    CHECK_MESSAGE(r.terms.distance == doctest::Approx(-0.26), "-(0.01 x^2 + (y - 2)^2) = -(0.01 + 0.25)");
    CHECK_MESSAGE(r.terms.velocity == doctest::Approx(-0.009), "-(1e-3 w1^2 + 5e-3 w2^2) = -(0.004 + 0.005)");
    CHECK_MESSAGE(r.terms.sum() == doctest::Approx(9.731), "10 - 0.26 - 0.009");
    CHECK_MESSAGE(r.terms.forward == 0.0, "no forward or control term in this task");
    CHECK_MESSAGE(r.terms.control == 0.0, "no forward or control term in this task");
  }

  TEST_CASE("5.3 InvertedDoublePendulum ends when the tip is at height 1 or below") {
    CHECK_MESSAGE(ch05::double_pendulum_rule(0.0, 1.0, 0.0, 0.0).terminated, "y = 1 is y <= 1: fallen");
    CHECK_MESSAGE(!ch05::double_pendulum_rule(0.0, 1.0001, 0.0, 0.0).terminated, "y = 1.0001 is still up");
    CHECK_MESSAGE(ch05::double_pendulum_rule(0.3, 0.2, 5.0, 5.0).terminated, "a tip near the cart has fallen");
    // The distance is a cost, not a reward: a tip far to the side or low pays for it even while up.
    CHECK_MESSAGE(ch05::double_pendulum_rule(5.0, 1.2, 0.0, 0.0).terms.distance == doctest::Approx(-0.89),
                  "-(0.01 * 25 + 0.8^2) = -0.89");
  }

  TEST_CASE("5.3 the InvertedDoublePendulum task uses the rule") {
    auto task = rl::make_task("InvertedDoublePendulum");
    rl::Rng rng(3);
    task->reset(rng);
    const std::vector<double> still = {0.0};
    const rl::StepResult first = task->step(std::span<const double>(still));
    CHECK_MESSAGE(first.terms.healthy == 10.0, "the task's step pays the rule's alive bonus");
    CHECK_MESSAGE(first.terms.distance < 0.0, "near the start the tip is below y = 2: a distance cost");
    CHECK_MESSAGE(first.terms.distance > -1.0, "near the start the tip is about 1.2 high, not fallen");
    int steps = 1;
    const std::vector<double> push = {1.0};
    while (!task->done() && steps < 1000) {
      task->step(std::span<const double>(push));
      ++steps;
    }
    CHECK_MESSAGE(steps < 1000, "a cart pushed one way the whole time lets the poles fall before the time limit");
  }
}
