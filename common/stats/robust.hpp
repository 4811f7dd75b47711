// The statistics chapter 10 reports beyond the paper: robust aggregates and interval estimates of
// Agarwal et al. 2021 ("Deep RL at the edge of the statistical precipice", the rliable library),
// and the stability numbers of the paper's Table 1.
//
//   const double iqm = rl::stats::interquartile_mean(final_scores);
//   const rl::stats::Interval ci = rl::stats::stratified_bootstrap(
//       scores_per_task, rl::stats::pooled_interquartile_mean, 0.95, 10000, seed);
//
// Vocabulary: a *group* is one task's scores, one value per seed (run); `Groups` holds one group per
// task. Groups may have different sizes; each group is resampled to its own size.
//
// Degenerate input, for every function here: an empty list (of values, of groups, or any empty group)
// throws std::invalid_argument with a one-line message, and so does a NaN anywhere in the data (a NaN
// has no place in an order, and std::sort is undefined with one). Infinities are ordered values.
// One value, and all values equal, are ordinary cases whose results each comment states.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace rl::stats {

using Groups = std::vector<std::vector<double>>;  // groups[task][seed]

// An estimate and an interval around it. For a bootstrap: low <= high, but the estimate need not
// lie between them (the percentile interval is not centred on the estimate).
struct Interval {
  double estimate = 0, low = 0, high = 0;
};

// ---- Aggregates ---------------------------------------------------------------------------------

// The mean: the sum (left to right) divided by n, except that when every value is the same v it is
// v itself, which sum / n can miss by a rounding ((0.1 + 0.1 + 0.1) / 3 != 0.1).
double mean(std::span<const double> x);

// The interquartile mean (IQM), scipy.stats.trim_mean(x, 0.25): sort, drop k = floor(n / 4) values
// from each end, and take the mean of the n - 2k values left. For n < 4, k = 0: the plain mean.
// n = 4 and n = 5 drop one value from each end; n = 8 drops two.
double interquartile_mean(std::span<const double> x);

// The IQM of all the scores of all the groups, pooled into one list (rliable's aggregate IQM: the
// 25% trimmed mean of every run of every task). A statistic for stratified_bootstrap.
double pooled_interquartile_mean(const Groups& groups);

// The q-th quantile, q in [0, 1], by linear interpolation between order statistics: with the values
// sorted, x_(0) <= ... <= x_(n-1), and h = (n - 1) q, j = floor(h): x_(j) + (h - j) (x_(j+1) - x_(j)).
// This is numpy's default method ("linear"; Hyndman and Fan's type 7): q = 0 gives the minimum,
// q = 1 the maximum, q = 0.5 the usual median. One value: that value for every q. Throws for q
// outside [0, 1].
double quantile(std::vector<double> x, double q);

// numpy.percentile: quantile(x, q / 100), q in [0, 100].
double percentile(std::vector<double> x, double q);

// The linear map that sends `low` to 0 and `high` to 1: (score - low) / (high - low). Chapter 10
// uses low = the random policy's mean return and high = the published TD3 score at 1M steps, per
// task (the numbers live with the chapter, not here), so 1 means "as good as published TD3".
// Throws if low == high or either is not finite.
double normalize(double score, double low, double high);
std::vector<double> normalize(std::span<const double> scores, double low, double high);

// ---- Bootstrap intervals ------------------------------------------------------------------------

// A statistic of the groups: the IQM of all scores, the mean of per-task means, ...
using GroupStatistic = std::function<double(const Groups&)>;

// The stratified percentile bootstrap (Efron and Tibshirani 1993, ch. 13; rliable's
// StratifiedBootstrap). estimate = statistic(groups). Each of `resamples` resamples replaces every
// group of n values by n values drawn from it uniformly with replacement (strata are tasks: a task
// never lends seeds to another), and applies the statistic to the resampled groups. low and high
// are the (1 - confidence) / 2 and (1 + confidence) / 2 quantiles (type 7, as `quantile`) of those
// resampled statistics.
// Randomness: the stream Rng::stream(seed, "stratified_bootstrap"), drawn resample by resample,
// group by group, value by value, so the result is the same to the bit for the same seed and build.
// Degenerate cases: a group of one value (one seed) is resampled to itself; when every group has
// one value, or all values are equal, every resample equals the data and low = high = estimate
// (for a statistic that depends only on the values). Throws for confidence outside (0, 1),
// resamples < 1, or a statistic that returns NaN.
Interval stratified_bootstrap(const Groups& groups, const GroupStatistic& statistic, double confidence,
                              int resamples, std::uint64_t seed);

// One group, the mean: stratified_bootstrap({x}, the mean of the single group, ...), same stream,
// same numbers.
Interval bootstrap_mean(std::span<const double> x, double confidence, int resamples, std::uint64_t seed);

// ---- Comparing two algorithms -------------------------------------------------------------------

// The probability of improvement of X over Y (Agarwal et al. 2021, section 4.3): for each task t,
//   P(X_t > Y_t) + 0.5 P(X_t = Y_t) = (#{(i, j): x_ti > y_tj} + 0.5 #{(i, j): x_ti = y_tj}) / (n_t m_t)
// over all n_t m_t pairs of a seed of X and a seed of Y, which is the Mann-Whitney U statistic of
// x_t divided by n_t m_t; then the plain average over tasks (every task weighs the same, whatever
// its seed counts). 0.5 means "no better, no worse"; x = y gives exactly 0.5. x and y must have the
// same number of tasks; within a task they may have different numbers of seeds.
double probability_of_improvement(const Groups& x, const Groups& y);

// Its stratified bootstrap interval: each resample redraws x's and y's seeds within each task,
// independently (x's groups first, then y's), from Rng::stream(seed, "probability_of_improvement").
// The interval is as in stratified_bootstrap; estimate = probability_of_improvement(x, y).
Interval probability_of_improvement_interval(const Groups& x, const Groups& y, double confidence, int resamples,
                                             std::uint64_t seed);

// The performance profile (the run-score distribution): for each tau, the fraction of runs whose
// score is strictly greater than tau, numpy.mean(scores > tau). No taus: an empty result.
std::vector<double> performance_profile(std::span<const double> scores, std::span<const double> taus);

// ---- Table 1: stability ---------------------------------------------------------------------------

// The standard deviation with `ddof` delta degrees of freedom, numpy.std(x, ddof=ddof):
// sqrt(sum_i (x_i - mean)^2 / (n - ddof)). One value: 0 with ddof 0; throws if n <= ddof or ddof < 0.
double standard_deviation(std::span<const double> x, int ddof);

// Table 1's per-seed number: the standard deviation of the returns of a seed's last `last_k`
// training episodes, standard_deviation(the last min(last_k, n) of returns, ddof), like numpy's
// np.std(returns[-last_k:]). The paper's code uses numpy's default, ddof 0 (the population
// standard deviation); scripts/stability_table.sh prints ddof 1. Throws if last_k == 0.
double per_seed_std(std::span<const double> returns, std::size_t last_k, int ddof);

// Table 1's entry: the largest per_seed_std over the seeds (one list of episode returns per seed).
double max_over_seeds(const Groups& returns_per_seed, std::size_t last_k, int ddof);

// The Student t interval of a mean: mean(x) -/+ t_{(1 + confidence) / 2, n - 1} s / sqrt(n), with
// s the standard deviation of ddof 1 (the quantile from Boost.Math's students_t). One value:
// low = high = estimate = that value (no spread to measure, and no interval is claimed); all values
// equal: low = high = estimate = that value exactly. Throws for confidence outside (0, 1).
Interval t_interval(std::span<const double> x, double confidence);

// The t interval of the mean of per_seed_std over the seeds: how stable an algorithm is on
// average, with its uncertainty across seeds.
Interval per_seed_std_interval(const Groups& returns_per_seed, std::size_t last_k, int ddof, double confidence);

// ---- Failure analysis ---------------------------------------------------------------------------

// How often an agent falls back after it first reaches a level: the number of evaluations strictly
// below `threshold` after the first evaluation >= threshold (0 if none reaches it). For example
// {10, 50, 40, 60, 30} with threshold 50: reached at index 1, then 40 and 30 are below: 2.
int count_drops_after_reaching(std::span<const double> eval_means, double threshold);

}  // namespace rl::stats
