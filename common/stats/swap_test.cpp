// The swap criteria (see swap_test.hpp). Welch's test itself is exercise 9.1, in
// solutions/09_conservative_td3/welch.cpp.
#include "stats/swap_test.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace rl::stats {

const std::vector<std::string>& criterion_names() {
  static const std::vector<std::string> names = {"welch", "mean", "margin", "bernstein", "bootstrap", "paired"};
  return names;
}

double bernstein_width(int n, double variance, double span, double delta) {
  const double l = std::log(2.0 / delta);
  return std::sqrt(2.0 * variance * l / n) + 7.0 * span * l / (3.0 * (n - 1));
}

namespace {

void need(const Summary& s, int n, const std::string& criterion, const char* side) {
  if (s.n < n)
    throw std::invalid_argument(fmt::format("{}: needs at least {} {} returns, got {}", criterion, n, side, s.n));
}

}  // namespace

Decision decide(const std::vector<double>& online, const std::vector<double>& target, const CriterionConfig& c,
                Rng& rng) {
  for (const auto* v : {&online, &target})
    for (double x : *v)
      if (!std::isfinite(x)) throw std::invalid_argument("swap test: every return must be finite");
  if (!(c.confidence > 0 && c.confidence < 1))
    throw std::invalid_argument(fmt::format("swap test: confidence {} is not in (0, 1)", c.confidence));
  Decision d;
  d.criterion = c.name;
  d.online = summarize(online);
  d.target = summarize(target);
  const double delta = 1.0 - c.confidence;
  if (c.name == "welch" || c.name == "margin") {
    need(d.online, 2, c.name, "online");
    need(d.target, 2, c.name, "target");
    const double eps = c.name == "margin" ? (c.relative_margin ? c.margin * std::abs(d.target.mean) : c.margin) : 0.0;
    const WelchResult w = welch_test(d.online, d.target, eps);
    d.statistic = w.statistic;
    if (!std::isnan(w.dof)) d.dof = w.dof;
    d.p_value = w.p_value;
    d.swap = w.p_value < delta;
  } else if (c.name == "mean") {
    need(d.online, 1, c.name, "online");
    need(d.target, 1, c.name, "target");
    d.statistic = d.online.mean - d.target.mean;
    d.swap = d.online.mean > d.target.mean;
  } else if (c.name == "bernstein") {
    need(d.online, 2, c.name, "online");
    need(d.target, 2, c.name, "target");
    const double span = c.range_high - c.range_low;
    if (!(span > 0)) throw std::invalid_argument("bernstein: needs the returns' range (low < high)");
    for (const auto* v : {&online, &target})
      for (double x : *v)
        if (x < c.range_low || x > c.range_high)
          throw std::invalid_argument(fmt::format("bernstein: the return {} is outside the range [{}, {}]", x,
                                                  c.range_low, c.range_high));
    const double lower = d.online.mean - bernstein_width(d.online.n, d.online.std * d.online.std, span, delta / 2);
    const double upper = d.target.mean + bernstein_width(d.target.n, d.target.std * d.target.std, span, delta / 2);
    d.statistic = lower - upper;  // > 0: the intervals are separated
    d.swap = lower > upper;
  } else if (c.name == "bootstrap") {
    need(d.online, 1, c.name, "online");
    need(d.target, 1, c.name, "target");
    if (c.bootstrap_resamples < 1) throw std::invalid_argument("bootstrap: needs at least one resample");
    std::vector<double> diffs(static_cast<std::size_t>(c.bootstrap_resamples));
    auto resampled_mean = [&rng](const std::vector<double>& v) {
      double s = 0;
      for (std::size_t i = 0; i < v.size(); ++i) s += v[rng.uniform_int(v.size())];
      return s / static_cast<double>(v.size());
    };
    int at_most_zero = 0;
    for (auto& x : diffs) {
      x = resampled_mean(online) - resampled_mean(target);
      at_most_zero += x <= 0;
    }
    std::sort(diffs.begin(), diffs.end());
    // The lower delta-quantile of the resampled differences (the percentile method, one-sided).
    const auto k = static_cast<std::size_t>(std::floor(delta * static_cast<double>(diffs.size())));
    const double lower = diffs[std::min(k, diffs.size() - 1)];
    d.statistic = d.online.mean - d.target.mean;
    d.p_value = static_cast<double>(at_most_zero) / static_cast<double>(diffs.size());
    d.swap = lower > 0;
  } else if (c.name == "paired") {
    if (online.size() != target.size())
      throw std::invalid_argument(fmt::format("paired: needs as many online as target returns, got {} and {}",
                                              online.size(), target.size()));
    need(d.online, 2, c.name, "online");
    std::vector<double> diff(online.size());
    for (std::size_t i = 0; i < diff.size(); ++i) diff[i] = online[i] - target[i];
    const Summary s = summarize(diff);
    d.dof = s.n - 1;
    if (s.std == 0) {
      d.statistic = s.mean > 0 ? HUGE_VAL : (s.mean < 0 ? -HUGE_VAL : 0.0);
      d.p_value = s.mean > 0 ? 0.0 : 1.0;
    } else {
      d.statistic = s.mean / (s.std / std::sqrt(s.n));
      d.p_value = boost::math::cdf(boost::math::complement(boost::math::students_t(s.n - 1), d.statistic));
    }
    d.swap = *d.p_value < delta;
  } else {
    throw std::invalid_argument(fmt::format("unknown swap criterion '{}'; allowed: {}", c.name, fmt::join(criterion_names(), ", ")));
  }
  return d;
}

}  // namespace rl::stats
