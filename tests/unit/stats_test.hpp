// What the statistics tests share (tests/unit/test_stats_robust.cpp and the exercise tests of
// chapter 10): the committed scipy/numpy oracle, a relative comparison, and a worked statistic.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "stats/robust.hpp"

namespace stats_test {
namespace st = rl::stats;
using st::Groups;
using Vec = std::vector<double>;

// tests/data/stats/oracle.json, written by tests/data/stats/make_oracle.py.
inline const nlohmann::json& oracle() {
  static const nlohmann::json j =
      nlohmann::json::parse(rl::read_file(std::string(RL_TEST_DATA) + "/stats/oracle.json"));
  return j;
}

// Within 1e-12 relative (scipy and numpy sum pairwise, we sum left to right: the last bits differ).
// An expected 0 must come out within 1e-12 of 0.
inline bool close(double actual, double expected) {
  if (expected == 0) return std::abs(actual) <= 1e-12;
  return std::abs(actual - expected) <= 1e-12 * std::abs(expected);
}

#define CHECK_CLOSE(actual, expected)          \
  do {                                         \
    const double a_ = (actual), e_ = (expected); \
    const std::string got_ = fmt::format("{} vs {}", a_, e_); \
    CAPTURE(got_);                             \
    CHECK(close(a_, e_));                      \
  } while (0)

inline double mean_of_task_means(const Groups& g) {
  double s = 0;
  for (const auto& task : g) s += st::mean(task);
  return s / static_cast<double>(g.size());
}

}  // namespace stats_test
