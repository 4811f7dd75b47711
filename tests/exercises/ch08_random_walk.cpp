// Chapter 08's exercises: the closed form of the stationary distribution (8.2), checked by detailed
// balance and against a simulated walk (errata 4-5); the transition matrix (8.1), worked by hand;
// and power iteration, against detailed balance and by hand.
#include <doctest/doctest.h>

#include <cmath>
#include <numeric>

#include "08_random_walk/random_walk.hpp"

TEST_SUITE("ch08") {
  TEST_CASE("8.1 closed form is stationary: detailed balance for every q") {
    // A distribution of this walk is stationary exactly when the flow up from bin k equals the flow
    // down from bin k + 1: P(k) q = P(k + 1) (1 - q) for every k (the walk only moves one bin).
    for (int bins : {2, 5, 21}) {
      for (double q : {0.05, 0.3, 0.5, 0.6, 0.75, 0.9, 0.99}) {
        CAPTURE(bins);
        CAPTURE(q);
        const auto cf = ch08::stationary_closed_form(q, bins);
        REQUIRE(cf.size() == static_cast<std::size_t>(bins));
        CHECK_MESSAGE(std::accumulate(cf.begin(), cf.end(), 0.0) == doctest::Approx(1.0).epsilon(1e-12),
                      "the entries of a distribution sum to 1");
        for (int k = 0; k + 1 < bins; ++k) {
          const double up = cf[k] * q, down = cf[k + 1] * (1 - q);
          CAPTURE(k);
          CHECK_MESSAGE(std::abs(up - down) < 1e-12,
                        "P(k) q must equal P(k+1) (1-q): the flows between two bins balance");
        }
      }
    }
  }

  TEST_CASE("8.1 the special cases: q = 1/2 uniform, q = 1 and q = 0 at the ends, r^k by hand") {
    for (double p : ch08::stationary_closed_form(0.5, 4)) CHECK(p == doctest::Approx(0.25));
    const auto top = ch08::stationary_closed_form(1.0, 6);
    CHECK(top[5] == 1.0);
    CHECK(top[0] == 0.0);
    const auto bottom = ch08::stationary_closed_form(0.0, 6);
    CHECK(bottom[0] == 1.0);
    // q = 2/3: r = 2, three bins: P = (1, 2, 4) / 7.
    const auto three = ch08::stationary_closed_form(2.0 / 3.0, 3);
    CHECK(three[0] == doctest::Approx(1.0 / 7));
    CHECK(three[1] == doctest::Approx(2.0 / 7));
    CHECK(three[2] == doctest::Approx(4.0 / 7));
  }

  TEST_CASE("8.1 no overflow with many bins") {
    // q = 0.9: r = 9, and 9^2000 overflows a double; the distribution itself is fine.
    const auto p = ch08::stationary_closed_form(0.9, 2001);
    double sum = 0;
    for (double x : p) {
      REQUIRE(std::isfinite(x));
      sum += x;
    }
    CHECK(sum == doctest::Approx(1.0));
    CHECK(p.back() == doctest::Approx(1 - 1.0 / 9));  // top bin: (1 - s) with s = 1/9
  }

  TEST_CASE("8.1 closed form agrees with a simulated walk") {
    rl::Rng rng(17);
    const int bins = 11;
    const std::int64_t steps = 400000;
    const auto cf = ch08::stationary_closed_form(0.7, bins);
    const auto sim = ch08::stationary_simulation(0.7, bins, steps, 1000, rng);
    // The walk is correlated; 0.01 is several standard errors at this length for every bin.
    for (int k = 0; k < bins; ++k)
      CHECK(std::abs(sim[k] - cf[k]) < 0.01);
  }

  TEST_CASE("8.2 the transition matrix on 3 bins, by hand") {
    // q = 0.7: from bin 0, up to 1 (0.7) or down, which stays in 0 (0.3); from bin 1, to 2 (0.7) or
    // 0 (0.3); from bin 2, up stays in 2 (0.7), down to 1 (0.3).
    const std::vector<double> expected = {0.3, 0.7, 0.0,  //
                                          0.3, 0.0, 0.7,  //
                                          0.0, 0.3, 0.7};
    const auto p = ch08::transition_matrix(0.7, 3);
    REQUIRE_MESSAGE(p.size() == 9, "a (bins x bins) matrix, row-major: 9 entries for 3 bins");
    for (std::size_t i = 0; i < 9; ++i) {
      CAPTURE(i / 3);  // the row: the bin the walk is in
      CAPTURE(i % 3);  // the column: the bin it moves to
      CHECK_MESSAGE(p[i] == doctest::Approx(expected[i]), "rows [0.3 0.7 0], [0.3 0 0.7], [0 0.3 0.7]");
    }
  }

  TEST_CASE("8.2 the transition matrix: rows sum to 1, both moves merge in one bin") {
    const auto one = ch08::transition_matrix(0.25, 1);
    REQUIRE(one.size() == 1);
    CHECK_MESSAGE(one[0] == doctest::Approx(1.0), "one bin: up and down both stay, so P(0, 0) = q + (1 - q) = 1");
    for (double q : {0.0, 0.4, 1.0}) {
      const auto p = ch08::transition_matrix(q, 6);
      for (int k = 0; k < 6; ++k) {
        double row = 0;
        for (int j = 0; j < 6; ++j) {
          const double x = p[k * 6 + j];
          row += x;
          if (std::abs(j - k) > 1) CHECK_MESSAGE(x == 0.0, "the walk moves at most one bin per step");
        }
        CAPTURE(q);
        CAPTURE(k);
        CHECK_MESSAGE(row == doctest::Approx(1.0), "every row of a transition matrix sums to 1");
      }
      CHECK_MESSAGE(p[5 * 6 + 5] == doctest::Approx(q), "at the top bin, up stays: P(K, K) = q");
      CHECK_MESSAGE(p[0] == doctest::Approx(1 - q), "at the bottom bin, down stays: P(0, 0) = 1 - q");
    }
  }

  TEST_CASE("8.3 power iteration on 2 bins, by hand") {
    // q = 0.7, two bins: both rows are (0.3, 0.7), so one step from the uniform (0.5, 0.5) reaches
    // (0.3, 0.7) with an L1 change of 0.2 + 0.2 = 0.4, and the second step changes nothing.
    const ch08::PowerIteration r = ch08::stationary_power_iteration(0.7, 2);
    REQUIRE(r.distribution.size() == 2);
    CHECK_MESSAGE(r.distribution[0] == doctest::Approx(0.3), "pi = (0.3, 0.7) after the first step");
    CHECK_MESSAGE(r.distribution[1] == doctest::Approx(0.7), "pi = (0.3, 0.7) after the first step");
    CHECK_MESSAGE(r.iterations == 2, "iteration 1 changes pi by 0.4; iteration 2 by 0 < tol, and stops");
    CHECK_MESSAGE(r.last_change < 1e-14, "the last change is the one below tol that stopped the loop");
    const ch08::PowerIteration capped = ch08::stationary_power_iteration(0.7, 2, 1e-14, 1);
    CHECK_MESSAGE(capped.iterations == 1, "max_iterations = 1: one iteration, whatever its change");
    CHECK_MESSAGE(capped.last_change == doctest::Approx(0.4), "|0.3 - 0.5| + |0.7 - 0.5| = 0.4");
  }

  TEST_CASE("8.3 power iteration reaches the stationary distribution, and stops at tol") {
    for (double q : {0.2, 0.5, 0.8}) {
      CAPTURE(q);
      const ch08::PowerIteration r = ch08::stationary_power_iteration(q, 9);
      REQUIRE(r.distribution.size() == 9);
      CHECK_MESSAGE(r.last_change < 1e-14, "it stops at the first L1 change below tol = 1e-14");
      for (int k = 0; k + 1 < 9; ++k) {
        CAPTURE(k);
        CHECK_MESSAGE(std::abs(r.distribution[k] * q -
                               r.distribution[k + 1] * (1 - q)) < 1e-12,
                      "stationary: P(k) q = P(k+1) (1-q), the flows between two bins balance");
      }
    }
    // q = 1/2: every column of P also sums to 1, so the uniform start is already stationary: the
    // first iteration changes nothing and is the last.
    CHECK_MESSAGE(ch08::stationary_power_iteration(0.5, 9).iterations == 1,
                  "q = 1/2 starts at its stationary distribution: one iteration, counted");
    const ch08::PowerIteration loose = ch08::stationary_power_iteration(0.8, 9, 1e-3);
    const ch08::PowerIteration tight = ch08::stationary_power_iteration(0.8, 9, 1e-9);
    CHECK_MESSAGE(loose.last_change < 1e-3, "the loop runs until the change is below tol");
    CHECK_MESSAGE(loose.iterations < tight.iterations, "a smaller tol takes more iterations");
  }

  TEST_CASE("the paper's printed formula is not a distribution (errata 4)") {
    const auto printed = ch08::paper_formula_as_printed(0.7, 21);
    const double sum = std::accumulate(printed.begin(), printed.end(), 0.0);
    CHECK(std::abs(sum - 1.0) > 0.1);
  }
}
