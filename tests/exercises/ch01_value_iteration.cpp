// Chapter 01 exercise tests (1.1 one-step look-ahead, 1.2 Bellman optimality backup, 1.3 the Value
// Iteration loop). Built against solutions/ (test_ch01) and the learner's exercises/ (test_ch01_mine).
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>

#include "01_value_iteration/value_iteration.hpp"
#include "random/rng.hpp"

namespace {

using ch01::Matrix;
using ch01::Vector;

// Two states, two actions, deterministic (tests/data/two_state.txt):
// state 0: action 0 stays (reward 1), action 1 goes to state 1 (reward 0);
// state 1: action 0 stays (reward 2), action 1 goes to state 0 (reward 0).
rl::Mdp two_state() {
  rl::Mdp m;
  m.name = "two_state";
  m.n_states = 2;
  m.n_actions = 2;
  m.outcomes = {{{0, 1.0, 1.0}}, {{1, 1.0, 0.0}}, {{1, 1.0, 2.0}}, {{0, 1.0, 0.0}}};
  m.terminal = {false, false};
  return m;
}

// v^pi by a dense linear solve, written here independently of chapter 02.
Vector value_of(const rl::Mdp& mdp, const ch01::Policy& pi, double gamma) {
  Matrix a = Matrix::Identity(mdp.n_states, mdp.n_states);
  Vector r = Vector::Zero(mdp.n_states);
  for (int s = 0; s < mdp.n_states; ++s)
    for (const auto& o : mdp.at(s, pi[s])) {
      a(s, o.next) -= gamma * o.prob;
      r(s) += o.prob * o.reward;
    }
  return a.partialPivLu().solve(r);
}

double sup(const Vector& v) { return v.lpNorm<Eigen::Infinity>(); }

}  // namespace

TEST_SUITE("ch01") {
  TEST_CASE("1.1 one-step look-ahead on the two-state MDP") {
    // q(s,a) = r(s,a) + gamma v(next) with v = (1, 2), gamma = 0.9, worked by hand:
    const Matrix q = ch01::one_step_lookahead(two_state(), Vector{{1.0, 2.0}}, 0.9);
    REQUIRE(q.rows() == 2);
    REQUIRE(q.cols() == 2);
    CHECK(q(0, 0) == doctest::Approx(1.9).epsilon(1e-12));  // 1 + 0.9 * 1
    CHECK(q(0, 1) == doctest::Approx(1.8).epsilon(1e-12));  // 0 + 0.9 * 2
    CHECK(q(1, 0) == doctest::Approx(3.8).epsilon(1e-12));  // 2 + 0.9 * 2
    CHECK(q(1, 1) == doctest::Approx(0.9).epsilon(1e-12));  // 0 + 0.9 * 1
  }

  TEST_CASE("1.1 one-step look-ahead averages over slippery FrozenLake's three directions") {
    const rl::Mdp m = rl::make_tabular_task("FrozenLake4x4", true);
    Vector v = Vector::Zero(16);
    v(10) = 0.6;
    // State 14, action RIGHT: right enters the goal 15 (reward 1), down hits the wall (stays at 14),
    // up goes to 10. q = 1/3 (1 + g v(15)) + 1/3 g v(14) + 1/3 g v(10), with v(15) = v(14) = 0.
    const Matrix q = ch01::one_step_lookahead(m, v, 0.5);
    CHECK(q(14, 2) == doctest::Approx((1.0 + 0.5 * 0.6) / 3.0).epsilon(1e-12));
    CHECK(q(5, 0) == 0.0);  // a hole: absorbing, reward 0
  }

  TEST_CASE("1.2 Bellman optimality backup takes the best action in every state") {
    const Vector tv = ch01::bellman_optimality_backup(two_state(), Vector{{1.0, 2.0}}, 0.9);
    REQUIRE(tv.size() == 2);
    CHECK(tv(0) == doctest::Approx(1.9).epsilon(1e-12));  // max(1.9, 1.8)
    CHECK(tv(1) == doctest::Approx(3.8).epsilon(1e-12));  // max(3.8, 0.9)
  }

  TEST_CASE("1.2 Bellman optimality backup is a gamma-contraction in the sup norm") {
    const rl::Mdp m = rl::make_tabular_task("FrozenLake8x8", true);
    rl::Rng rng(1);
    for (int trial = 0; trial < 20; ++trial) {
      Vector v(64), w(64);
      for (int s = 0; s < 64; ++s) {
        v(s) = rng.uniform(-5, 5);
        w(s) = rng.uniform(-5, 5);
      }
      const double gamma = 0.95;
      const double lhs =
          sup(ch01::bellman_optimality_backup(m, v, gamma) - ch01::bellman_optimality_backup(m, w, gamma));
      CHECK(lhs <= gamma * sup(v - w) + 1e-12);
    }
  }

  TEST_CASE("1.3 Value Iteration solves the two-state MDP in closed form") {
    // gamma = 0.9: staying in state 1 forever is worth 2 / (1 - 0.9) = 20. In state 0, staying is
    // worth 1 / (1 - 0.9) = 10 and moving is worth 0 + 0.9 * 20 = 18, so v* = (18, 20), pi* = (1, 0).
    const auto r = ch01::value_iteration(two_state(), 0.9, 1e-12, Vector::Zero(2), 100000);
    CHECK(r.converged);
    CHECK(std::abs(r.v(0) - 18.0) < 1e-9);
    CHECK(std::abs(r.v(1) - 20.0) < 1e-9);
    CHECK(r.policy == ch01::Policy{1, 0});
  }

  TEST_CASE("1.3 the stopping rule's guarantee: ||v_k - v*|| <= gamma epsilon / (1 - gamma)") {
    for (const double gamma : {0.5, 0.9, 0.99}) {
      for (const double epsilon : {1e-2, 1e-4, 1e-8}) {
        const rl::Mdp m = rl::make_tabular_task("FrozenLake8x8", true);
        const auto r = ch01::value_iteration(m, gamma, epsilon, Vector::Zero(64), 1000000);
        REQUIRE(r.converged);
        REQUIRE(r.deltas.size() >= 2);
        CHECK(r.deltas.back() <= epsilon);
        CHECK(r.deltas[r.deltas.size() - 2] > epsilon);  // it stopped at the first k that met the rule
        // v*: the exact value (a linear solve) of the greedy policy of a near-exact v.
        const auto tight = ch01::value_iteration(m, gamma, 1e-14, Vector::Zero(64), 10000000);
        const Vector v_star = value_of(m, tight.policy, gamma);
        REQUIRE(sup(ch01::bellman_optimality_backup(m, v_star, gamma) - v_star) < 1e-12);  // it is the fixed point
        CAPTURE(gamma);
        CAPTURE(epsilon);
        CHECK(sup(r.v - v_star) <= ch01::stopping_guarantee(gamma, epsilon) + 1e-12);
      }
    }
  }

  TEST_CASE("1.3 the rate bound ||v_k - v*|| <= gamma^k ||v_0 - v*|| holds at every iteration") {
    const double gamma = 0.9;
    for (const char* task : {"FrozenLake4x4", "FrozenLake8x8", "Gridworld"}) {
      const rl::Mdp m = rl::make_tabular_task(task, true);
      const auto exact = ch01::value_iteration(m, gamma, 1e-14, Vector::Zero(m.n_states), 1000000);
      const Vector v_star = value_of(m, exact.policy, gamma);
      rl::Rng rng(5);
      Vector v0(m.n_states);
      for (int s = 0; s < m.n_states; ++s) v0(s) = rng.uniform(-10, 10);
      const double e0 = sup(v0 - v_star);
      int checked = 0;
      ch01::value_iteration(m, gamma, 1e-10, v0, 100000, [&](int k, const Vector& v) {
        CHECK(sup(v - v_star) <= std::pow(gamma, k) * e0 + 1e-10);
        ++checked;
      });
      CHECK(checked > 10);
    }
  }

  TEST_CASE("1.3 successive changes shrink by at least gamma, and max_iterations is respected") {
    const rl::Mdp m = rl::make_tabular_task("FrozenLake8x8", true);
    const auto r = ch01::value_iteration(m, 0.99, 1e-300, Vector::Zero(64), 50);
    CHECK_FALSE(r.converged);
    CHECK(r.iterations == 50);
    REQUIRE(r.deltas.size() == 50);
    for (std::size_t k = 1; k < r.deltas.size(); ++k) CHECK(r.deltas[k] <= 0.99 * r.deltas[k - 1] + 1e-15);
  }

  TEST_CASE("1.3 FrozenLake 4x4: 100 backups with gamma = 1 give gym's 'optimum = 0.74'") {
    // With gamma = 1 and v_0 = 0, v_k(s) is the best probability of reaching the goal within k steps
    // (the reward is 1 on entering the goal, which is absorbing). gym registers FrozenLake-v1 4x4 with
    // a 100-step limit and the comment "optimum = 0.74". Without a limit the best probability is
    // higher (about 0.82): the time limit is part of the task.
    const rl::Mdp m = rl::make_tabular_task("FrozenLake4x4", true);
    const auto r = ch01::value_iteration(m, 1.0, 0.0, Vector::Zero(16), 100);
    CHECK(r.iterations == 100);
    CHECK(r.v(0) == doctest::Approx(0.74).epsilon(0.01));
    const auto unlimited = ch01::value_iteration(m, 1.0, 1e-12, Vector::Zero(16), 10000000);
    CHECK(unlimited.v(0) > 0.8);
  }

  TEST_CASE("greedy policy (given code): best action, ties to the lowest index") {
    Matrix q(2, 3);
    q << 1.0, 3.0, 2.0,  //
        5.0, 5.0, 5.0 - 1e-15;
    CHECK(ch01::greedy_policy(q) == ch01::Policy{1, 0});
  }
}
