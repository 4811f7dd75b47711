// Chapter 05's exercises: Hopper's reward (5.1) and termination (5.2), against values worked out
// by hand from gym v0.21 hopper.py (docs/reference/tasks.md 1.3), and inside the real task.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "05_mujoco_tasks/hopper_rules.hpp"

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
}
