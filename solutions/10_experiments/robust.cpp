// Robust aggregates, bootstrap intervals and Table 1's stability numbers (common/stats/robust.hpp):
// chapter 10's statistics. Exercises 10.1 (the interquartile mean) and 10.2 (the stratified bootstrap).
#include "stats/robust.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

#include "core/error.hpp"
#include "random/rng.hpp"

namespace rl::stats {
namespace {

// The checks every function starts with: a name for the message, and no empty list or NaN.
void require_values(std::span<const double> x, const char* where) {
  if (x.empty()) throw std::invalid_argument(fmt::format("{}: needs at least one value", where));
  for (double v : x)
    if (std::isnan(v)) throw std::invalid_argument(fmt::format("{}: a value is NaN", where));
}

void require_groups(const Groups& groups, const char* where) {
  if (groups.empty()) throw std::invalid_argument(fmt::format("{}: needs at least one group", where));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].empty()) throw std::invalid_argument(fmt::format("{}: group {} is empty", where, g));
    require_values(groups[g], where);
  }
}

void require_confidence(double confidence, const char* where) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument(fmt::format("{}: confidence {} is not in (0, 1)", where, confidence));
}

// Type 7 on values already sorted. numpy interpolates from the nearer end (its _lerp): a + (b - a) t
// for t < 0.5, b - (b - a) (1 - t) otherwise, so a weight near 1 lands on b without rounding.
double quantile_of_sorted(const std::vector<double>& s, double q) {
  const double h = static_cast<double>(s.size() - 1) * q;
  const double j = std::floor(h);
  const auto i = static_cast<std::size_t>(j);
  if (i + 1 >= s.size()) return s.back();  // q = 1, or a single value
  const double t = h - j, a = s[i], b = s[i + 1];
  return t < 0.5 ? a + (b - a) * t : b - (b - a) * (1 - t);
}

// The percentile interval from the resampled statistics (sorted here, once for both ends).
Interval percentile_interval(double estimate, std::vector<double> resampled, double confidence) {
  if (std::isnan(estimate)) throw std::invalid_argument("bootstrap: the statistic returned NaN on the data");
  for (double v : resampled)
    if (std::isnan(v)) throw std::invalid_argument("bootstrap: the statistic returned NaN on a resample");
  std::sort(resampled.begin(), resampled.end());
  return {estimate, quantile_of_sorted(resampled, (1 - confidence) / 2),
          quantile_of_sorted(resampled, (1 + confidence) / 2)};
}

// One resample: out[g] gets groups[g].size() values drawn from groups[g] with replacement. `out`
// has the shape of `groups` already, so no resample allocates.
void resample_into(const Groups& groups, Groups& out, Rng& rng) {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::vector<double>& from = groups[g];
    for (double& v : out[g]) v = from[rng.uniform_int(from.size())];
  }
}

void check_resamples(int resamples, const char* where) {
  if (resamples < 1)
    throw std::invalid_argument(fmt::format("{}: needs at least one resample, got {}", where, resamples));
}

}  // namespace

double mean(std::span<const double> x) {
  require_values(x, "mean");
  if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x[0]; })) return x[0];
  double sum = 0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double interquartile_mean(std::span<const double> x) {
  require_values(x, "interquartile_mean");
  // EXERCISE 10.1 BEGIN: the interquartile mean, eq. (10.1)
  // HINT: sort a copy; drop k = floor(n / 4) values from each end (scipy's trim_mean(x, 0.25));
  // HINT: return mean() of the n - 2k in the middle (for n < 4, k = 0: the plain mean).
  std::vector<double> s(x.begin(), x.end());
  std::sort(s.begin(), s.end());
  const std::size_t k = s.size() / 4;  // floor(0.25 n), as scipy's int(0.25 * n)
  return mean(std::span<const double>(s).subspan(k, s.size() - 2 * k));
  // EXERCISE 10.1 END
}

double pooled_interquartile_mean(const Groups& groups) {
  require_groups(groups, "pooled_interquartile_mean");
  std::vector<double> all;
  for (const auto& g : groups) all.insert(all.end(), g.begin(), g.end());
  return interquartile_mean(all);
}

double quantile(std::vector<double> x, double q) {
  require_values(x, "quantile");
  if (!(q >= 0 && q <= 1)) throw std::invalid_argument(fmt::format("quantile: q = {} is not in [0, 1]", q));
  std::sort(x.begin(), x.end());
  return quantile_of_sorted(x, q);
}

double percentile(std::vector<double> x, double q) {
  if (!(q >= 0 && q <= 100)) throw std::invalid_argument(fmt::format("percentile: q = {} is not in [0, 100]", q));
  return quantile(std::move(x), q / 100);
}

double normalize(double score, double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high) || low == high)
    throw std::invalid_argument(fmt::format("normalize: needs finite low != high, got [{}, {}]", low, high));
  return (score - low) / (high - low);
}

std::vector<double> normalize(std::span<const double> scores, double low, double high) {
  std::vector<double> out;
  out.reserve(scores.size());
  for (double s : scores) out.push_back(normalize(s, low, high));
  return out;
}

Interval stratified_bootstrap(const Groups& groups, const GroupStatistic& statistic, double confidence,
                              int resamples, std::uint64_t seed) {
  require_groups(groups, "stratified_bootstrap");
  require_confidence(confidence, "stratified_bootstrap");
  check_resamples(resamples, "stratified_bootstrap");
  Rng rng = Rng::stream(seed, "stratified_bootstrap");
  // EXERCISE 10.2 BEGIN: the stratified percentile bootstrap, eq. (10.2)
  // HINT: `resamples` times: fill a copy of `groups` with resample_into(groups, copy, rng) (each
  // HINT: task's seeds drawn with replacement, the task keeping its size), and keep statistic(copy).
  // HINT: return percentile_interval(statistic(groups), the kept values, confidence).
  Groups buffer = groups;
  std::vector<double> stats(resamples);
  for (double& s : stats) {
    resample_into(groups, buffer, rng);
    s = statistic(buffer);
  }
  return percentile_interval(statistic(groups), std::move(stats), confidence);
  // EXERCISE 10.2 END
}

Interval bootstrap_mean(std::span<const double> x, double confidence, int resamples, std::uint64_t seed) {
  require_values(x, "bootstrap_mean");
  const Groups one = {std::vector<double>(x.begin(), x.end())};
  return stratified_bootstrap(one, [](const Groups& g) { return mean(g[0]); }, confidence, resamples, seed);
}

double probability_of_improvement(const Groups& x, const Groups& y) {
  require_groups(x, "probability_of_improvement");
  require_groups(y, "probability_of_improvement");
  if (x.size() != y.size())
    throw std::invalid_argument(
        fmt::format("probability_of_improvement: x has {} tasks and y has {}", x.size(), y.size()));
  double sum = 0;
  for (std::size_t t = 0; t < x.size(); ++t) {
    // Count in halves, as integers: 2 per win, 1 per tie. Exact, whatever the seed counts.
    std::uint64_t halves = 0;
    for (double a : x[t])
      for (double b : y[t]) halves += a > b ? 2 : (a == b ? 1 : 0);
    const double pairs = static_cast<double>(x[t].size()) * static_cast<double>(y[t].size());
    sum += static_cast<double>(halves) / (2 * pairs);
  }
  return sum / static_cast<double>(x.size());
}

Interval probability_of_improvement_interval(const Groups& x, const Groups& y, double confidence, int resamples,
                                             std::uint64_t seed) {
  const double estimate = probability_of_improvement(x, y);  // checks x and y
  require_confidence(confidence, "probability_of_improvement_interval");
  check_resamples(resamples, "probability_of_improvement_interval");
  Rng rng = Rng::stream(seed, "probability_of_improvement");
  Groups bx = x, by = y;
  std::vector<double> stats(resamples);
  for (double& s : stats) {
    resample_into(x, bx, rng);
    resample_into(y, by, rng);
    s = probability_of_improvement(bx, by);
  }
  return percentile_interval(estimate, std::move(stats), confidence);
}

std::vector<double> performance_profile(std::span<const double> scores, std::span<const double> taus) {
  require_values(scores, "performance_profile");
  for (double tau : taus)
    if (std::isnan(tau)) throw std::invalid_argument("performance_profile: a tau is NaN");
  std::vector<double> s(scores.begin(), scores.end());
  std::sort(s.begin(), s.end());
  std::vector<double> out;
  out.reserve(taus.size());
  for (double tau : taus) {
    // upper_bound: the first score > tau; everything from there on counts.
    const auto above = s.end() - std::upper_bound(s.begin(), s.end(), tau);
    out.push_back(static_cast<double>(above) / static_cast<double>(s.size()));
  }
  return out;
}

double standard_deviation(std::span<const double> x, int ddof) {
  require_values(x, "standard_deviation");
  if (ddof < 0 || x.size() <= static_cast<std::size_t>(ddof))
    throw std::invalid_argument(
        fmt::format("standard_deviation: needs more than ddof = {} values, got {}", ddof, x.size()));
  const double m = mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - static_cast<std::size_t>(ddof)));
}

double per_seed_std(std::span<const double> returns, std::size_t last_k, int ddof) {
  if (last_k == 0) throw std::invalid_argument("per_seed_std: last_k must be at least 1");
  const std::size_t k = std::min(last_k, returns.size());
  return standard_deviation(returns.subspan(returns.size() - k), ddof);
}

double max_over_seeds(const Groups& returns_per_seed, std::size_t last_k, int ddof) {
  require_groups(returns_per_seed, "max_over_seeds");
  double best = -HUGE_VAL;
  for (const auto& r : returns_per_seed) best = std::max(best, per_seed_std(r, last_k, ddof));
  return best;
}

Interval t_interval(std::span<const double> x, double confidence) {
  require_values(x, "t_interval");
  require_confidence(confidence, "t_interval");
  const double m = mean(x);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (*lo == *hi) return {m, m, m};  // one value, or all equal: mean(x) is that value exactly
  const double n = static_cast<double>(x.size());
  const double t = boost::math::quantile(boost::math::students_t(n - 1), (1 + confidence) / 2);
  const double half = t * standard_deviation(x, 1) / std::sqrt(n);
  return {m, m - half, m + half};
}

Interval per_seed_std_interval(const Groups& returns_per_seed, std::size_t last_k, int ddof, double confidence) {
  require_groups(returns_per_seed, "per_seed_std_interval");
  std::vector<double> stds;
  for (const auto& r : returns_per_seed) stds.push_back(per_seed_std(r, last_k, ddof));
  return t_interval(stds, confidence);
}

int count_drops_after_reaching(std::span<const double> eval_means, double threshold) {
  require_values(eval_means, "count_drops_after_reaching");
  if (std::isnan(threshold)) throw std::invalid_argument("count_drops_after_reaching: the threshold is NaN");
  const auto first = std::find_if(eval_means.begin(), eval_means.end(), [&](double v) { return v >= threshold; });
  if (first == eval_means.end()) return 0;
  return static_cast<int>(std::count_if(first + 1, eval_means.end(), [&](double v) { return v < threshold; }));
}

}  // namespace rl::stats
