// Chapter 10's exercises: 10.1 the interquartile mean and 10.2 the stratified bootstrap
// (solutions/10_experiments/robust.cpp), by hand, against scipy's trim_mean (the committed oracle
// of tests/data/stats/), in their degenerate cases, and for determinism.
#include <doctest/doctest.h>

#include <stdexcept>

#include "random/rng.hpp"
#include "stats/robust.hpp"
#include "unit/stats_test.hpp"

using namespace stats_test;  // NOLINT: the tests' shared names

TEST_SUITE("ch10") {
  TEST_CASE("10.1 interquartile_mean: by hand, n < 4, and scipy.stats.trim_mean(x, 0.25)") {
    CHECK(st::interquartile_mean(Vec{3.0}) == 3.0);            // n = 1: k = 0, the value
    CHECK(st::interquartile_mean(Vec{5, 1, 3}) == 3.0);        // n = 3: k = 0, the plain mean 9 / 3
    CHECK(st::interquartile_mean(Vec{4, 1, 3, 2}) == 2.5);     // 1 2 3 4, k = 1: mean(2, 3)
    CHECK(st::interquartile_mean(Vec{10, 1, 2, 3, 4}) == 3.0); // 1 2 3 4 10, k = 1: mean(2, 3, 4); the outlier is gone
    CHECK(st::interquartile_mean(Vec{9, -50, 1, 2, 3, 4, 5, 70}) == 3.5);  // k = 2: mean(2, 3, 4, 5)
    CHECK(st::interquartile_mean(Vec(7, 0.1)) == 0.1);        // all equal: that value, exactly
    CHECK_THROWS_AS(st::interquartile_mean(Vec{}), std::invalid_argument);
    CHECK_THROWS_AS(st::interquartile_mean(Vec{1, NAN, 2}), std::invalid_argument);
    for (const auto& c : oracle()["trim_mean"]) {
      CAPTURE(c["x"].dump());
      CHECK_CLOSE(st::interquartile_mean(c["x"].get<Vec>()), c["expected"].get<double>());
    }
    // Pooled: the IQM of all the groups' values together. 1..8 pooled from two groups: mean(3, 4, 5, 6).
    CHECK(st::pooled_interquartile_mean(Groups{{8, 1, 2}, {7, 3, 4, 5, 6}}) == 4.5);
    CHECK_THROWS_AS(st::pooled_interquartile_mean(Groups{{1}, {}}), std::invalid_argument);
  }

  TEST_CASE("10.2 stratified_bootstrap: degenerate cases give zero width at the value") {
    // All values equal: every resample is the data, so low = high = estimate = 2.5.
    const st::Interval flat = st::stratified_bootstrap(Groups{{2.5, 2.5, 2.5}, {2.5, 2.5}},
                                                       st::pooled_interquartile_mean, 0.95, 200, 1);
    CHECK((flat.estimate == 2.5 && flat.low == 2.5 && flat.high == 2.5));
    const st::Interval flat_mean = st::bootstrap_mean(Vec(5, 0.1), 0.95, 200, 1);
    CHECK((flat_mean.estimate == 0.1 && flat_mean.low == 0.1 && flat_mean.high == 0.1));
    // One seed per task: each task resamples to itself. The mean of task means: (1 + 5 + 3) / 3.
    const st::Interval single = st::stratified_bootstrap(Groups{{1}, {5}, {3}}, mean_of_task_means, 0.95, 200, 1);
    CHECK((single.estimate == 3.0 && single.low == 3.0 && single.high == 3.0));
    // One resample: both ends are that resample's statistic.
    const st::Interval r1 = st::bootstrap_mean(Vec{1, 2, 3}, 0.9, 1, 4);
    CHECK(r1.low == r1.high);
    CHECK_THROWS_AS(st::bootstrap_mean(Vec{1, 2}, 0.0, 100, 1), std::invalid_argument);
    CHECK_THROWS_AS(st::bootstrap_mean(Vec{1, 2}, 1.0, 100, 1), std::invalid_argument);
    CHECK_THROWS_AS(st::bootstrap_mean(Vec{1, 2}, 0.9, 0, 1), std::invalid_argument);
    CHECK_THROWS_AS(st::bootstrap_mean(Vec{}, 0.9, 10, 1), std::invalid_argument);
    CHECK_THROWS_AS(st::stratified_bootstrap(Groups{{1}, {}}, mean_of_task_means, 0.9, 10, 1), std::invalid_argument);
    CHECK_THROWS_AS(st::stratified_bootstrap(Groups{{1, 2}}, [](const Groups&) { return NAN; }, 0.9, 10, 1),
                    std::invalid_argument);
  }

  TEST_CASE("10.2 stratified_bootstrap: each group keeps its size and its own values; a worked distribution") {
    // Groups of different sizes: the statistic sees 8 values drawn from group 0 and 1 from group 1.
    const Groups g = {{1, 2, 3, 4, 5, 6, 7, 8}, {100}};
    bool shapes_ok = true;
    const st::Interval i = st::stratified_bootstrap(
        g,
        [&](const Groups& r) {
          shapes_ok = shapes_ok && r.size() == 2 && r[0].size() == 8 && r[1].size() == 1 && r[1][0] == 100;
          for (double v : r[0]) shapes_ok = shapes_ok && v >= 1 && v <= 8 && v == std::floor(v);
          return st::mean(r[0]);
        },
        0.95, 500, 3);
    CHECK(shapes_ok);
    CHECK(i.estimate == 4.5);
    CHECK((i.low >= 1 && i.low < 4.5 && i.high > 4.5 && i.high <= 8));
    // x = {0, 1}: a resample's mean is 0, 0.5 or 1 with probabilities 1/4, 1/2, 1/4. With 4000
    // resamples about 1000 (standard deviation 27) are 0 and 1000 are 1, far more than the 2.5% (100)
    // at each end, so the 95% interval is [0, 1] exactly; the 40% interval, the 30% and 70%
    // quantiles, falls inside the run of 0.5s (from about 25% to 75%), so it is [0.5, 0.5].
    const st::Interval coin = st::bootstrap_mean(Vec{0, 1}, 0.95, 4000, 11);
    CHECK((coin.estimate == 0.5 && coin.low == 0.0 && coin.high == 1.0));
    const st::Interval half = st::bootstrap_mean(Vec{0, 1}, 0.4, 4000, 11);
    CHECK((half.low == 0.5 && half.high == 0.5));
  }

  TEST_CASE("10.2 stratified_bootstrap: the same seed gives the same bits, another seed another interval") {
    rl::Rng rng = rl::Rng::stream(5, "test_stats_robust");
    Groups g(4);
    for (auto& task : g)
      for (int s = 0; s < 7; ++s) task.push_back(rng.normal(100, 30));
    const st::Interval a = st::stratified_bootstrap(g, st::pooled_interquartile_mean, 0.95, 1000, 42);
    const st::Interval b = st::stratified_bootstrap(g, st::pooled_interquartile_mean, 0.95, 1000, 42);
    const st::Interval c = st::stratified_bootstrap(g, st::pooled_interquartile_mean, 0.95, 1000, 43);
    CHECK((a.estimate == b.estimate && a.low == b.low && a.high == b.high));
    CHECK(a.estimate == c.estimate);
    CHECK((a.low != c.low || a.high != c.high));
    CHECK((a.low < a.estimate && a.estimate < a.high));
    // bootstrap_mean is the one-group case of stratified_bootstrap, draw for draw.
    const st::Interval m1 = st::bootstrap_mean(g[0], 0.9, 500, 8);
    const st::Interval m2 = st::stratified_bootstrap(Groups{g[0]}, [](const Groups& r) { return st::mean(r[0]); },
                                                     0.9, 500, 8);
    CHECK((m1.estimate == m2.estimate && m1.low == m2.low && m1.high == m2.high));
  }

}
