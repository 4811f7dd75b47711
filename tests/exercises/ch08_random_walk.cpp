// Chapter 08's exercise: the closed form of the stationary distribution (8.2), against power
// iteration of the transition matrix and against simulation (errata 4-5).
#include <doctest/doctest.h>

#include <cmath>
#include <numeric>

#include "08_random_walk/random_walk.hpp"

TEST_SUITE("ch08") {
  TEST_CASE("8.1 closed form equals power iteration of the chain, for every q") {
    for (int bins : {2, 5, 21}) {
      for (double q : {0.05, 0.3, 0.5, 0.6, 0.75, 0.9, 0.99}) {
        CAPTURE(bins);
        CAPTURE(q);
        const auto cf = ch08::stationary_closed_form(q, bins);
        const auto power = ch08::stationary_power_iteration(q, bins);
        REQUIRE(cf.size() == static_cast<std::size_t>(bins));
        CHECK(std::accumulate(cf.begin(), cf.end(), 0.0) == doctest::Approx(1.0).epsilon(1e-12));
        for (int k = 0; k < bins; ++k)  // power iteration stops at an L1 change of 1e-14
          CHECK(std::abs(cf[static_cast<std::size_t>(k)] - power.distribution[static_cast<std::size_t>(k)]) < 1e-11);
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
      CHECK(std::abs(sim[static_cast<std::size_t>(k)] - cf[static_cast<std::size_t>(k)]) < 0.01);
  }

  TEST_CASE("the paper's printed formula is not a distribution (errata 4)") {
    const auto printed = ch08::paper_formula_as_printed(0.7, 21);
    const double sum = std::accumulate(printed.begin(), printed.end(), 0.0);
    CHECK(std::abs(sum - 1.0) > 0.1);
  }
}
