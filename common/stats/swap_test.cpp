// The swap criteria (see swap_test.hpp). Welch's test itself is exercise 9.1, in
// solutions/09_conservative_td3/welch.cpp, and the paired test exercise 9.3, in paired.cpp there.
#include "stats/swap_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace rl::stats {

double bernstein_width(int n, double variance, double span, double delta) {
  const double l = std::log(2.0 / delta);
  return std::sqrt(2.0 * variance * l / n) + 7.0 * span * l / (3.0 * (n - 1));
}

namespace {

void need(const Summary& s, int n, const std::string& criterion, const char* side) {
  if (s.n < n)
    throw std::invalid_argument(fmt::format("{}: needs at least {} {} returns, got {}", criterion, n, side, s.n));
}

// What every criterion gets: both samples, their summaries in `d` (9.1), and delta = 1 - confidence.
struct Test {
  const std::vector<double>& online;
  const std::vector<double>& target;
  const CriterionConfig& c;
  double delta;
  Rng& rng;
};

// welch (9.2)-(9.4) and margin (the same test of mean_online - eps > mean_target).
void welch_criterion(const Test& t, Decision& d) {
  need(d.online, 2, t.c.name, "online");
  need(d.target, 2, t.c.name, "target");
  const CriterionConfig& c = t.c;
  const double eps = c.name == "margin" ? (c.relative_margin ? c.margin * std::abs(d.target.mean) : c.margin) : 0.0;
  const WelchResult w = welch_test(d.online, d.target, eps);
  d.statistic = w.statistic;
  if (!std::isnan(w.dof)) d.dof = w.dof;
  d.p_value = w.p_value;
  d.swap = w.p_value < t.delta;
}

// mean: the larger sample mean wins, no confidence (the paper's "empirical estimate of the mean").
void mean_criterion(const Test& t, Decision& d) {
  need(d.online, 1, t.c.name, "online");
  need(d.target, 1, t.c.name, "target");
  d.statistic = d.online.mean - d.target.mean;
  d.swap = d.online.mean > d.target.mean;
}

// bernstein (9.8): the empirical Bernstein intervals, delta/2 on each side, must be separated.
void bernstein_criterion(const Test& t, Decision& d) {
  need(d.online, 2, t.c.name, "online");
  need(d.target, 2, t.c.name, "target");
  const CriterionConfig& c = t.c;
  const double span = c.range_high - c.range_low;
  if (!(span > 0)) throw std::invalid_argument("bernstein: needs the returns' range (low < high)");
  for (const auto* v : {&t.online, &t.target})
    for (double x : *v)
      if (x < c.range_low || x > c.range_high)
        throw std::invalid_argument(fmt::format("bernstein: the return {} is outside the range [{}, {}]", x,
                                                c.range_low, c.range_high));
  const double lower = d.online.mean - bernstein_width(d.online.n, d.online.std * d.online.std, span, t.delta / 2);
  const double upper = d.target.mean + bernstein_width(d.target.n, d.target.std * d.target.std, span, t.delta / 2);
  d.statistic = lower - upper;  // > 0: the intervals are separated
  d.swap = lower > upper;
}

// bootstrap: the lower delta-quantile of resampled mean differences must be above 0.
void bootstrap_criterion(const Test& t, Decision& d) {
  need(d.online, 1, t.c.name, "online");
  need(d.target, 1, t.c.name, "target");
  if (t.c.bootstrap_resamples < 1) throw std::invalid_argument("bootstrap: needs at least one resample");
  std::vector<double> diffs(t.c.bootstrap_resamples);
  auto resampled_mean = [&rng = t.rng](const std::vector<double>& v) {
    double s = 0;
    for (std::size_t i = 0; i < v.size(); ++i) s += v[rng.uniform_int(v.size())];
    return s / static_cast<double>(v.size());
  };
  int at_most_zero = 0;
  for (auto& x : diffs) {
    x = resampled_mean(t.online) - resampled_mean(t.target);
    at_most_zero += x <= 0;
  }
  std::sort(diffs.begin(), diffs.end());
  // The lower delta-quantile of the resampled differences (the percentile method, one-sided).
  const auto k = static_cast<std::size_t>(std::floor(t.delta * static_cast<double>(diffs.size())));
  const double lower = diffs[std::min(k, diffs.size() - 1)];
  d.statistic = d.online.mean - d.target.mean;
  d.p_value = static_cast<double>(at_most_zero) / static_cast<double>(diffs.size());
  d.swap = lower > 0;
}

// paired (9.9): a one-sided t-test on the per-episode differences (both actors on the same starts).
void paired_criterion(const Test& t, Decision& d) {
  const WelchResult r = paired_test(t.online, t.target);  // it refuses unequal sizes and fewer than 2 pairs
  d.statistic = r.statistic;
  d.dof = r.dof;
  d.p_value = r.p_value;
  d.swap = r.p_value < t.delta;
}

using Criterion = void (*)(const Test&, Decision&);
const std::vector<std::pair<std::string, Criterion>>& criteria() {
  static const std::vector<std::pair<std::string, Criterion>> table = {
      {"welch", welch_criterion},         {"mean", mean_criterion},           {"margin", welch_criterion},
      {"bernstein", bernstein_criterion}, {"bootstrap", bootstrap_criterion}, {"paired", paired_criterion}};
  return table;
}

}  // namespace

const std::vector<std::string>& criterion_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, _] : criteria()) n.push_back(name);
    return n;
  }();
  return names;
}

Decision decide(const std::vector<double>& online, const std::vector<double>& target, const CriterionConfig& c,
                Rng& rng) {
  for (const auto* v : {&online, &target})
    for (double x : *v)
      if (!std::isfinite(x)) throw std::invalid_argument("swap test: every return must be finite");
  if (!(c.confidence > 0 && c.confidence < 1))
    throw std::invalid_argument(fmt::format("swap test: confidence {} is not in (0, 1)", c.confidence));
  const auto& table = criteria();
  const auto it = std::find_if(table.begin(), table.end(), [&](const auto& e) { return e.first == c.name; });
  if (it == table.end())
    throw std::invalid_argument(
        fmt::format("unknown swap criterion '{}'; allowed: {}", c.name, fmt::join(criterion_names(), ", ")));
  Decision d;
  d.criterion = c.name;
  d.online = summarize(online);
  d.target = summarize(target);
  it->second(Test{online, target, c, 1.0 - c.confidence, rng}, d);
  return d;
}

}  // namespace rl::stats
