// Every swap criterion on constructed samples: a clear win, a clear loss, a tie, zero variance on
// one or both sides, and samples too small; the Bernstein width against the worked example of
// docs/reference/algorithms.md 5.2; bootstrap determinism.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "stats/swap_test.hpp"

namespace {
using rl::stats::decide;
rl::stats::CriterionConfig criterion(const std::string& name) {
  rl::stats::CriterionConfig c;
  c.name = name;
  c.range_low = 0;
  c.range_high = 1000;
  c.bootstrap_resamples = 2000;
  return c;
}
const std::vector<double> kHigh = {900, 920, 910, 930, 905, 915, 925, 935, 908, 912};
const std::vector<double> kLow = {500, 520, 510, 530, 505, 515, 525, 535, 508, 512};
const std::vector<double> kFlat(10, 1000.0), kFlatLow(10, 990.0);
}  // namespace

TEST_SUITE("swap_criteria") {
  TEST_CASE("clear win, clear loss and tie, for every criterion") {
    for (const auto& name : rl::stats::criterion_names()) {
      CAPTURE(name);
      rl::Rng rng(1);
      const auto c = criterion(name);
      // The Bernstein bound keeps a term of order range / n, so it needs many episodes: 1000 here.
      auto repeat = [&](const std::vector<double>& v) {
        if (name != "bernstein") return v;
        std::vector<double> r;
        for (int k = 0; k < 100; ++k) r.insert(r.end(), v.begin(), v.end());
        return r;
      };
      CHECK(decide(repeat(kHigh), repeat(kLow), c, rng).swap);
      CHECK_FALSE(decide(repeat(kLow), repeat(kHigh), c, rng).swap);
      CHECK_FALSE(decide(repeat(kHigh), repeat(kHigh), c, rng).swap);
    }
  }

  TEST_CASE("zero variance on both sides: a strictly greater mean swaps, a tie does not") {
    for (const auto& name : rl::stats::criterion_names()) {
      if (name == "bernstein") continue;  // its bound keeps a range term even without variance
      CAPTURE(name);
      rl::Rng rng(2);
      const auto c = criterion(name);
      CHECK(decide(kFlat, kFlatLow, c, rng).swap);
      CHECK_FALSE(decide(kFlat, kFlat, c, rng).swap);
      CHECK_FALSE(decide(kFlatLow, kFlat, c, rng).swap);
    }
  }

  TEST_CASE("zero variance on one side works through the usual formula") {
    rl::Rng rng(3);
    const auto d = decide(kHigh, kFlatLow, criterion("welch"), rng);  // online 914, target 990 flat
    CHECK_FALSE(d.swap);
    REQUIRE(d.dof);
    CHECK(*d.dof == doctest::Approx(9.0));
  }

  TEST_CASE("samples too small are refused with a message") {
    rl::Rng rng(4);
    const std::vector<double> one = {5.0};
    CHECK_THROWS_WITH_AS(decide(one, kLow, criterion("welch"), rng), "welch: needs at least 2 online returns, got 1",
                         std::invalid_argument);
    CHECK_THROWS_AS(decide(kLow, one, criterion("bernstein"), rng), std::invalid_argument);
    CHECK_THROWS_AS(decide(kLow, one, criterion("paired"), rng), std::invalid_argument);  // unequal sizes
    CHECK(decide(one, std::vector<double>{4.0}, criterion("mean"), rng).swap);  // the mean needs no variance
    rl::stats::CriterionConfig unknown = criterion("median");
    CHECK_THROWS_AS(decide(kLow, kLow, unknown, rng), std::invalid_argument);
    rl::stats::CriterionConfig no_range = criterion("bernstein");
    no_range.range_high = 0;
    CHECK_THROWS_AS(decide(kHigh, kLow, no_range, rng), std::invalid_argument);
    const std::vector<double> bad = {1.0, NAN};
    CHECK_THROWS_AS(decide(bad, kLow, criterion("mean"), rng), std::invalid_argument);
  }

  TEST_CASE("margin: an improvement must exceed eps, absolute or relative") {
    rl::Rng rng(5);
    auto c = criterion("margin");
    c.margin = 300;  // 914 - 300 > 514: still a clear win
    CHECK(decide(kHigh, kLow, c, rng).swap);
    c.margin = 450;  // 914 - 450 < 514
    CHECK_FALSE(decide(kHigh, kLow, c, rng).swap);
    c.relative_margin = true;
    c.margin = 0.5;  // eps = 257
    CHECK(decide(kHigh, kLow, c, rng).swap);
    c.margin = 1.0;  // eps = 514
    CHECK_FALSE(decide(kHigh, kLow, c, rng).swap);
  }

  TEST_CASE("empirical Bernstein width: the worked example, and vacuous for small n") {
    // n = 10, delta = 0.05, V = 0.01, span 1: 0.0859 + 0.9564 = 1.042.
    CHECK(rl::stats::bernstein_width(10, 0.01, 1.0, 0.05) == doctest::Approx(1.042).epsilon(1e-3));
    // So with returns in [0, 1000] and 10 episodes, even 1000 against 0 is not enough.
    rl::Rng rng(6);
    CHECK_FALSE(decide(kFlat, std::vector<double>(10, 0.0), criterion("bernstein"), rng).swap);
  }

  TEST_CASE("bootstrap: same seed, same decision and p-value") {
    rl::Rng a(7), b(7);
    const std::vector<double> x = {10, 12, 9, 14, 11}, y = {9, 10, 8, 12, 10};
    const auto da = decide(x, y, criterion("bootstrap"), a), db = decide(x, y, criterion("bootstrap"), b);
    CHECK(da.swap == db.swap);
    CHECK(*da.p_value == *db.p_value);
  }
}
