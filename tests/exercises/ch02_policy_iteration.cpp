// Chapter 02 exercise tests (2.1 iterative policy evaluation, 2.2 exact policy evaluation, 2.3
// greedy policy improvement). Built against solutions/ (test_ch02) and exercises/ (test_ch02_mine);
// chapter 01's code always comes from solutions/.
#include <doctest/doctest.h>

#include <cmath>

#include "02_policy_iteration/policy_iteration.hpp"

namespace {

using ch02::Policy;
using ch02::Vector;

double sup(const Vector& v) { return v.lpNorm<Eigen::Infinity>(); }

// State 0, action 0: stay w.p. 0.5 (reward 1) or go to state 1 w.p. 0.5 (reward 0); action 1: go to 1 (reward 0).
// State 1, both actions: stay (reward 2).
// For pi = (0, 0), gamma = 0.9: v(1) = 2 / 0.1 = 20; v(0) = 0.5 (1 + 0.9 v(0)) + 0.5 (0.9 * 20),
// so v(0) (1 - 0.45) = 0.5 + 9, v(0) = 9.5 / 0.55 = 17.2727...
rl::Mdp stochastic_two_state() {
  rl::Mdp m;
  m.name = "stochastic_two_state";
  m.n_states = 2;
  m.n_actions = 2;
  m.outcomes = {{{0, 0.5, 1.0}, {1, 0.5, 0.0}}, {{1, 1.0, 0.0}}, {{1, 1.0, 2.0}}, {{1, 1.0, 2.0}}};
  m.terminal = {false, false};
  return m;
}

// State 0: stay (reward 1). State 1: go to state 0 (reward 0). One action each. A sweep in state
// order updates v(0) first, so an in-place sweep (Gauss-Seidel) already uses the new v(0) in state
// 1, and a sweep from the old values (Jacobi) does not: after one sweep from 0 they differ.
rl::Mdp back_to_zero() {
  rl::Mdp m;
  m.name = "back_to_zero";
  m.n_states = 2;
  m.n_actions = 1;
  m.outcomes = {{{0, 1.0, 1.0}}, {{0, 1.0, 0.0}}};
  m.terminal = {false, false};
  return m;
}

}  // namespace

TEST_SUITE("ch02") {
  TEST_CASE("2.1 one sweep updates in place: a state sees the values already updated in this sweep") {
    const auto r = ch02::evaluate_policy_iterative(back_to_zero(), {0, 0}, 0.9, 1e-12, 1, Vector::Zero(2));
    REQUIRE(r.sweeps == 1);
    CHECK_MESSAGE(std::abs(r.v(0) - 1.0) < 1e-12, "v(0) = 1 + 0.9 * v(0) with v(0) = 0 before the sweep: 1");
    CHECK_MESSAGE(std::abs(r.v(1) - 0.9) < 1e-12,
                  "v(1) = 0 + 0.9 * v(0) with the v(0) = 1 of this sweep: 0.9; 0 means the sweep read the old values "
                  "(Jacobi), but Algorithm 3 updates v in place");
  }

  TEST_CASE("2.1 iterative policy evaluation matches the closed form") {
    const auto r = ch02::evaluate_policy_iterative(stochastic_two_state(), {0, 0}, 0.9, 1e-12, 100000, Vector::Zero(2));
    CHECK(std::abs(r.v(1) - 20.0) < 1e-9);
    CHECK(std::abs(r.v(0) - 9.5 / 0.55) < 1e-9);
    CHECK(r.sweeps > 10);
    CHECK(r.sweeps < 100000);
  }

  TEST_CASE("2.1 iterative policy evaluation stops after max_sweeps, and at once from the fixed point") {
    const auto capped = ch02::evaluate_policy_iterative(stochastic_two_state(), {0, 0}, 0.9, 1e-12, 3, Vector::Zero(2));
    CHECK(capped.sweeps == 3);
    const Vector fixed{{9.5 / 0.55, 20.0}};
    const auto at_fixed = ch02::evaluate_policy_iterative(stochastic_two_state(), {0, 0}, 0.9, 1e-9, 100, fixed);
    CHECK(at_fixed.sweeps == 1);
  }

  TEST_CASE("2.2 exact policy evaluation matches the closed form") {
    const Vector v = ch02::evaluate_policy_exact(stochastic_two_state(), {0, 0}, 0.9);
    REQUIRE(v.size() == 2);
    CHECK(std::abs(v(0) - 9.5 / 0.55) < 1e-12);
    CHECK(std::abs(v(1) - 20.0) < 1e-12);
    const Vector w = ch02::evaluate_policy_exact(stochastic_two_state(), {1, 0}, 0.9);
    CHECK(std::abs(w(0) - 18.0) < 1e-12);  // 0 + 0.9 * 20
  }

  TEST_CASE("2.2 exact and iterative evaluation agree on FrozenLake 8x8 to 1e-8") {
    const rl::Mdp m = rl::make_tabular_task("FrozenLake8x8", true);
    Policy pi(64);
    for (int s = 0; s < 64; ++s) pi[s] = (s * 7) % 4;
    const Vector exact = ch02::evaluate_policy_exact(m, pi, 0.95);
    const auto iterative = ch02::evaluate_policy_iterative(m, pi, 0.95, 1e-12, 1000000, Vector::Zero(64));
    CHECK(sup(exact - iterative.v) < 1e-8);
  }

  TEST_CASE("2.3 policy improvement chooses the greedy action") {
    // With v = (18, 20): in state 0, action 0 is worth 0.5 (1 + 16.2) + 0.5 (18) = 17.6 and action 1
    // is worth 18; in state 1 both actions are worth 20.
    const Policy p = ch02::improve_policy(stochastic_two_state(), Vector{{18.0, 20.0}}, 0.9, {0, 1});
    CHECK(p == Policy{1, 1});
  }

  TEST_CASE("2.3 policy improvement keeps the old action on ties") {
    const Policy p = ch02::improve_policy(stochastic_two_state(), Vector{{18.0, 20.0}}, 0.9, {1, 1});
    CHECK(p[1] == 1);  // both actions of state 1 are worth exactly the same
    const Policy q = ch02::improve_policy(stochastic_two_state(), Vector{{18.0, 20.0}}, 0.9, {1, 0});
    CHECK(q[1] == 0);
  }

  TEST_CASE("2.3 Policy Iteration, Value Iteration and the linear solve agree on FrozenLake to 1e-8") {
    for (const char* task : {"FrozenLake4x4", "FrozenLake8x8"}) {
      for (const bool slippery : {true, false}) {
        const rl::Mdp m = rl::make_tabular_task(task, slippery);
        const double gamma = 0.99;
        const Policy pi0(m.n_states, 0);
        const auto exact = ch02::policy_iteration(m, gamma, ch02::Evaluation::kExact, 1e-12, 1000, pi0);
        const auto iterative = ch02::policy_iteration(m, gamma, ch02::Evaluation::kIterative, 1e-12, 1000, pi0);
        const auto vi = ch01::value_iteration(m, gamma, 1e-12, Vector::Zero(m.n_states), 10000000);
        REQUIRE(exact.converged);
        REQUIRE(iterative.converged);
        const Vector v_star = ch02::evaluate_policy_exact(m, exact.policy, gamma);
        CAPTURE(task);
        CHECK(sup(exact.v - v_star) < 1e-12);
        CHECK(sup(iterative.v - v_star) < 1e-8);
        CHECK(sup(vi.v - v_star) < 1e-8);
        // Both final policies are optimal: their exact values equal v*.
        CHECK(sup(ch02::evaluate_policy_exact(m, iterative.policy, gamma) - v_star) < 1e-8);
        CHECK(sup(ch02::evaluate_policy_exact(m, vi.policy, gamma) - v_star) < 1e-8);
        // And v* is a fixed point of the Bellman optimality operator.
        CHECK(sup(ch01::bellman_optimality_backup(m, v_star, gamma) - v_star) < 1e-12);
      }
    }
  }

  TEST_CASE("2.3 Policy Iteration improves monotonically (the policy improvement theorem)") {
    const rl::Mdp m = rl::make_tabular_task("FrozenLake8x8", true);
    const auto r = ch02::policy_iteration(m, 0.99, ch02::Evaluation::kExact, 1e-12, 1000, Policy(64, 0));
    REQUIRE(r.converged);
    CHECK(r.iterations < 30);
    for (std::size_t k = 1; k < r.history.size(); ++k)
      CHECK((r.history[k].v - r.history[k - 1].v).minCoeff() >= -1e-12);
  }

  TEST_CASE("2.3 Approximate Policy Iteration stays inside 2 gamma epsilon / (1 - gamma)^2") {
    const rl::Mdp m = rl::make_tabular_task("FrozenLake8x8", true);
    const double gamma = 0.9;
    const auto pi = ch02::policy_iteration(m, gamma, ch02::Evaluation::kExact, 1e-12, 1000, Policy(64, 0));
    for (const double eps : {0.0, 0.001, 0.01, 0.05}) {
      rl::Rng rng(11);
      const auto steps = ch02::approximate_policy_iteration(m, gamma, eps, 60, ch02::ApiNoise::kSigns, pi.v, rng);
      REQUIRE(steps.size() == 61);
      for (std::size_t k = 30; k < steps.size(); ++k)
        CHECK(steps[k].suboptimality <= ch02::api_bound(gamma, eps) + 1e-12);
      if (eps == 0.0) CHECK(steps.back().suboptimality < 1e-12);  // no error: exact Policy Iteration
    }
  }
}
