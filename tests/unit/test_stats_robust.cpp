// The statistics of chapter 10 (common/stats/robust.hpp): every function on cases worked by hand
// (the working is in the comments) and against the values scipy and numpy give, stored once in
// tests/data/stats/oracle.json by tests/data/stats/make_oracle.py (this test needs no Python); then
// the bootstrap's degenerate cases, its determinism, and the coverage of its intervals.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "random/rng.hpp"
#include "stats/robust.hpp"
#include "unit/stats_test.hpp"

using namespace stats_test;  // NOLINT: the tests' shared names

TEST_SUITE("stats_robust") {
  TEST_CASE("percentile and quantile: type 7 by hand, and numpy.percentile") {
    const Vec x = {4, 1, 3, 2};  // sorted 1 2 3 4, h = 3 q
    CHECK(st::percentile(x, 0) == 1.0);
    CHECK(st::percentile(x, 25) == 1.75);  // h = 0.75: 1 + 0.75 (2 - 1)
    CHECK(st::percentile(x, 50) == 2.5);   // h = 1.5: 2 + 0.5 (3 - 2)
    CHECK(st::percentile(x, 100) == 4.0);
    CHECK(st::quantile(x, 0.5) == 2.5);
    CHECK(st::quantile(Vec{7.0}, 0.3) == 7.0);  // one value: that value for every q
    CHECK(st::quantile(Vec(5, 0.1), 0.37) == 0.1);  // all equal: that value, exactly
    CHECK_THROWS_AS(st::percentile(x, 101), std::invalid_argument);
    CHECK_THROWS_AS(st::quantile(x, -0.1), std::invalid_argument);
    CHECK_THROWS_AS(st::quantile(x, NAN), std::invalid_argument);
    CHECK_THROWS_AS(st::quantile(Vec{}, 0.5), std::invalid_argument);
    for (const auto& c : oracle()["percentile"]) {
      const Vec v = c["x"].get<Vec>(), q = c["q"].get<Vec>(), e = c["expected"].get<Vec>();
      for (std::size_t i = 0; i < q.size(); ++i) {
        CAPTURE(c["x"].dump());
        CAPTURE(q[i]);
        CHECK_CLOSE(st::percentile(v, q[i]), e[i]);
      }
    }
  }

  TEST_CASE("normalize: the random policy to 0, published TD3 to 1") {
    CHECK(st::normalize(500, 0, 1000) == 0.5);
    CHECK(st::normalize(-100, 100, 300) == -1.0);  // below the random policy: negative
    CHECK(st::normalize(Vec{100, 300, 500}, 100, 300) == Vec{0, 1, 2});
    CHECK_THROWS_AS(st::normalize(1, 5, 5), std::invalid_argument);
    CHECK_THROWS_AS(st::normalize(1, 0, INFINITY), std::invalid_argument);
  }

  TEST_CASE("probability_of_improvement: pairs counted by hand, and Mann-Whitney U / (n m) from scipy") {
    // x = {1, 2, 3} against y = {2, 2}: six pairs; 1 loses twice, 2 ties twice, 3 wins twice: (2 + 0.5 * 2) / 6.
    CHECK(st::probability_of_improvement(Groups{{1, 2, 3}}, Groups{{2, 2}}) == 0.5);
    CHECK(st::probability_of_improvement(Groups{{1, 2, 3}}, Groups{{0}}) == 1.0);
    // Two tasks weigh the same whatever their seed counts: (1 + 0.25) / 2; task 2 is 3 ties and 3 losses of 6.
    CHECK(st::probability_of_improvement(Groups{{9}, {7, 7, 7}}, Groups{{1, 2, 3, 4}, {7, 8}}) == 0.625);
    const Groups same = {{3, 1, 4, 1, 5}, {9, 2, 6}};
    CHECK(st::probability_of_improvement(same, same) == 0.5);
    CHECK_THROWS_AS(st::probability_of_improvement(Groups{{1}}, Groups{{1}, {2}}), std::invalid_argument);
    CHECK_THROWS_AS(st::probability_of_improvement(Groups{}, Groups{}), std::invalid_argument);
    CHECK_THROWS_AS(st::probability_of_improvement(Groups{{1}}, Groups{{}}), std::invalid_argument);
    for (const auto& c : oracle()["probability_of_improvement"]) {
      const Groups x = c["x"].get<Groups>(), y = c["y"].get<Groups>();
      const Vec per_task = c["per_task"].get<Vec>();
      for (std::size_t t = 0; t < x.size(); ++t)
        CHECK_CLOSE(st::probability_of_improvement(Groups{x[t]}, Groups{y[t]}), per_task[t]);
      CHECK_CLOSE(st::probability_of_improvement(x, y), c["expected"].get<double>());
    }
  }

  TEST_CASE("performance_profile: the fraction of runs strictly above tau, and numpy.mean(scores > tau)") {
    // scores 1 2 2 3: above 0: all four; above 1: three; above 2: one (2 is not above 2); above 3: none.
    CHECK(st::performance_profile(Vec{2, 1, 3, 2}, Vec{0, 1, 2, 2.5, 3}) == Vec{1, 0.75, 0.25, 0.25, 0});
    CHECK(st::performance_profile(Vec{2, 1}, Vec{}).empty());
    CHECK_THROWS_AS(st::performance_profile(Vec{}, Vec{1}), std::invalid_argument);
    CHECK_THROWS_AS(st::performance_profile(Vec{1}, Vec{NAN}), std::invalid_argument);
    for (const auto& c : oracle()["performance_profile"])
      CHECK(st::performance_profile(c["scores"].get<Vec>(), c["taus"].get<Vec>()) == c["expected"].get<Vec>());
  }

  TEST_CASE("standard_deviation, per_seed_std and max_over_seeds: by hand, and numpy.std") {
    CHECK(st::standard_deviation(Vec{5}, 0) == 0.0);  // one value, ddof 0: no spread
    CHECK_THROWS_AS(st::standard_deviation(Vec{5}, 1), std::invalid_argument);  // n - ddof = 0
    CHECK_THROWS_AS(st::standard_deviation(Vec{5, 6}, -1), std::invalid_argument);
    CHECK(st::standard_deviation(Vec(4, 0.1), 1) == 0.0);  // all equal: exactly 0
    for (const auto& c : oracle()["std"]) {
      CAPTURE(c["x"].dump());
      CHECK_CLOSE(st::standard_deviation(c["x"].get<Vec>(), c["ddof"].get<int>()), c["expected"].get<double>());
    }
    // The last two of {1, 100, 2, 4} are {2, 4}: mean 3, squared deviations 1 + 1;
    // ddof 0: sqrt(2 / 2), ddof 1: sqrt(2).
    const Vec returns = {1, 100, 2, 4};
    CHECK(st::per_seed_std(returns, 2, 0) == 1.0);
    CHECK(st::per_seed_std(returns, 2, 1) == std::sqrt(2.0));
    CHECK(st::per_seed_std(returns, 1000, 0) == st::standard_deviation(returns, 0));  // fewer than k: all of them
    CHECK_THROWS_AS(st::per_seed_std(returns, 0, 0), std::invalid_argument);
    CHECK(st::max_over_seeds(Groups{returns, {5, 5, 2, 4}, {0, 0, 0, 3}}, 2, 0) == 1.5);  // 1, 1, 1.5
    for (const auto& c : oracle()["per_seed_std"]) {
      const Groups seeds = c["returns_per_seed"].get<Groups>();
      const auto k = c["last_k"].get<std::size_t>();
      const int ddof = c["ddof"].get<int>();
      const Vec expected = c["per_seed"].get<Vec>();
      for (std::size_t s = 0; s < seeds.size(); ++s) CHECK_CLOSE(st::per_seed_std(seeds[s], k, ddof), expected[s]);
      CHECK_CLOSE(st::max_over_seeds(seeds, k, ddof), c["max"].get<double>());
    }
  }

  TEST_CASE("t_interval and per_seed_std_interval: by hand, degenerate cases, and a 40-digit t quantile (mpmath)") {
    // {1, 2, 3}: mean 2, s = 1, df 2, where the t quantile has a closed form (2p - 1) / sqrt(2 p (1 - p)):
    // p = 0.975 gives 0.95 / sqrt(0.04875) = 4.302652729749464 (scipy 1.10's t.ppf says ...911275,
    // wrong from the 10th digit: see make_oracle.py), half-width 4.3026... / sqrt(3).
    const double half = 0.95 / std::sqrt(0.04875) / std::sqrt(3.0);
    const st::Interval i = st::t_interval(Vec{1, 2, 3}, 0.95);
    CHECK(i.estimate == 2.0);
    CHECK_CLOSE(i.low, 2 - half);
    CHECK_CLOSE(i.high, 2 + half);
    const st::Interval one = st::t_interval(Vec{7.5}, 0.95);  // one seed: no interval is claimed
    CHECK((one.estimate == 7.5 && one.low == 7.5 && one.high == 7.5));
    const st::Interval flat = st::t_interval(Vec(6, 0.1), 0.95);  // all equal: zero width at the value
    CHECK((flat.estimate == 0.1 && flat.low == 0.1 && flat.high == 0.1));
    CHECK_THROWS_AS(st::t_interval(Vec{}, 0.95), std::invalid_argument);
    CHECK_THROWS_AS(st::t_interval(Vec{1, 2}, 1.0), std::invalid_argument);
    for (const auto& c : oracle()["t_interval"]) {
      CAPTURE(c["x"].dump());
      const st::Interval t = st::t_interval(c["x"].get<Vec>(), c["confidence"].get<double>());
      const Vec e = c["expected"].get<Vec>();
      CHECK_CLOSE(t.estimate, e[0]);
      CHECK_CLOSE(t.low, e[1]);
      CHECK_CLOSE(t.high, e[2]);
    }
    // Per-seed stds of the last 2 episodes: 1, 1, 1.5 (as above): the t interval of those three.
    const Groups seeds = {{1, 100, 2, 4}, {5, 5, 2, 4}, {0, 0, 0, 3}};
    const st::Interval p = st::per_seed_std_interval(seeds, 2, 0, 0.9);
    const st::Interval direct = st::t_interval(Vec{1, 1, 1.5}, 0.9);
    CHECK((p.estimate == direct.estimate && p.low == direct.low && p.high == direct.high));
    const st::Interval single = st::per_seed_std_interval(Groups{{1, 100, 2, 4}}, 2, 0, 0.9);
    CHECK((single.estimate == 1.0 && single.low == 1.0 && single.high == 1.0));
  }

  TEST_CASE("count_drops_after_reaching: by hand and against numpy") {
    CHECK(st::count_drops_after_reaching(Vec{10, 50, 40, 60, 30}, 50) == 2);  // reached at 50; 40 and 30 fall below
    CHECK(st::count_drops_after_reaching(Vec{10, 20, 30}, 50) == 0);          // never reached
    CHECK(st::count_drops_after_reaching(Vec{10, 20, 60}, 50) == 0);          // reached last
    CHECK(st::count_drops_after_reaching(Vec{40, 60, 50, 50, 49}, 50) == 1);  // 50 is not below 50; the 40 came before
    CHECK(st::count_drops_after_reaching(Vec{50}, 50) == 0);                  // one value
    CHECK_THROWS_AS(st::count_drops_after_reaching(Vec{}, 50), std::invalid_argument);
    for (const auto& c : oracle()["count_drops_after_reaching"])
      CHECK(st::count_drops_after_reaching(c["x"].get<Vec>(), c["threshold"].get<double>()) ==
            c["expected"].get<int>());
  }

  TEST_CASE("probability_of_improvement_interval: degenerate cases and determinism") {
    // Every x above every y, in every resample too: [1, 1] at 1.
    const st::Interval win = st::probability_of_improvement_interval(Groups{{5, 6, 7}, {9}}, Groups{{1, 2}, {3, 4}},
                                                                     0.95, 300, 1);
    CHECK((win.estimate == 1.0 && win.low == 1.0 && win.high == 1.0));
    const st::Interval tie = st::probability_of_improvement_interval(Groups{{3, 3}}, Groups{{3}}, 0.95, 300, 1);
    CHECK((tie.estimate == 0.5 && tie.low == 0.5 && tie.high == 0.5));
    rl::Rng rng = rl::Rng::stream(6, "test_stats_robust");
    Groups x(3), y(3);
    for (int t = 0; t < 3; ++t)
      for (int s = 0; s < 8; ++s) {
        x[t].push_back(rng.normal(1.0, 1.0));
        y[t].push_back(rng.normal(0.0, 1.0));
      }
    const st::Interval a = st::probability_of_improvement_interval(x, y, 0.95, 1000, 42);
    const st::Interval b = st::probability_of_improvement_interval(x, y, 0.95, 1000, 42);
    const st::Interval c = st::probability_of_improvement_interval(x, y, 0.95, 1000, 43);
    CHECK(a.estimate == st::probability_of_improvement(x, y));
    CHECK((a.estimate == b.estimate && a.low == b.low && a.high == b.high));
    CHECK((a.low != c.low || a.high != c.high));
    CHECK((0 <= a.low && a.low < a.estimate && a.estimate < a.high && a.high <= 1));
    CHECK_THROWS_AS(st::probability_of_improvement_interval(x, Groups{{1}}, 0.95, 10, 1), std::invalid_argument);
  }

  TEST_CASE("bootstrap_mean: the 95% interval covers the true mean about 90% of the time at n = 10") {
    // 2000 samples of 10 values from N(5, 2^2), each with its own bootstrap seed. The percentile
    // bootstrap of a mean is too narrow at small n: it is close to mean -/+ 1.96 s0 / sqrt(n) with s0
    // the standard deviation of ddof 0, whose coverage is P(|T_9| < 1.96 sqrt(9/10)) = 0.904
    // (simulations: numpy, 20,000 samples, 0.9036; this code, 20,000 samples, 0.9007). The count of
    // 2000 has a binomial standard deviation of sqrt(2000 * 0.90 * 0.10) = 13, so the bounds 88% and
    // 98% (1760 and 1960) lie 3 standard deviations below the expected 1802 and far above it: they
    // do not fail by chance, and they catch an interval that is too narrow (a resample of the wrong
    // size, a quantile at the wrong level) or too wide (even the exact t interval covers 95%).
    // This stream gives 1776 (88.8%), 1.9 standard deviations below the expectation.
    rl::Rng rng = rl::Rng::stream(2021, "coverage");
    int covered = 0;
    for (int k = 0; k < 2000; ++k) {
      Vec x(10);
      for (double& v : x) v = rng.normal(5.0, 2.0);
      const st::Interval i = st::bootstrap_mean(x, 0.95, 1000, static_cast<std::uint64_t>(k));
      covered += i.low <= 5.0 && 5.0 <= i.high;
    }
    CAPTURE(covered);
    CHECK(covered >= 1760);
    CHECK(covered <= 1960);
  }
}
