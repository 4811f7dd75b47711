// The swap criteria of Conservative TD3 (chapter 09): is the online actor better than the target
// actor, given a sample of evaluation returns of each? One interface, five rules:
//   welch      Welch's one-sided t-test, H1: mean_online > mean_target; swap iff p < 1 - confidence
//   mean       the means alone (no confidence; Section 5.4)
//   margin     Welch's test of H1: mean_online - eps > mean_target (eps absolute, or relative to |mean_target|)
//   bernstein  empirical Bernstein bounds with a known return range: swap iff the online mean's lower
//              bound exceeds the target mean's upper bound, each at (1 - confidence) / 2
//   bootstrap  a percentile interval of the difference of means (seeded resampling): swap iff its
//              lower (1 - confidence) quantile is above 0
//   paired     a one-sided paired t-test on online_i - target_i (both actors on the same start states)
// Standard deviations have ddof 1. Degrees of freedom are real-valued (Welch-Satterthwaite, not
// truncated). Zero variance on both sides (errata 10): swap iff the online mean is strictly greater.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "random/rng.hpp"
#include "stats/summary.hpp"  // Summary, summarize

namespace rl::stats {

// Welch's one-sided t-test of H1: mean(x) - shift > mean(y). Exercise 9.1 (solutions/09_conservative_td3/welch.cpp).
struct WelchResult {
  double statistic = 0;  // t = (mean_x - shift - mean_y) / sqrt(s_x^2 / n_x + s_y^2 / n_y)
  double dof = 0;        // Welch-Satterthwaite; NaN when both variances are 0
  double p_value = 1;    // P(T >= t) under H0 for T ~ Student t(dof)
};
WelchResult welch_test(const Summary& x, const Summary& y, double shift = 0.0);
// The paired one-sided t-test (9.9) on d_i = online_i - target_i: t = mean(d) / (s_d / sqrt(n)),
// n - 1 degrees of freedom, p = P(T >= t); s_d = 0: t is +-inf or 0 and p is 0 or 1, as in (9.4).
// Needs as many returns on each side, at least 2 (std::invalid_argument otherwise).
WelchResult paired_test(const std::vector<double>& online, const std::vector<double>& target);

// A criterion's settings. Each one's doc is its --help text, in add_criterion_settings
// (criterion_settings.cpp); range_low and range_high are --range's two numbers.
struct CriterionConfig {
  std::string name = "welch";
  double confidence = 0.9;
  double margin = 0.0;
  bool relative_margin = false;
  double range_low = 0, range_high = 0;
  int bootstrap_resamples = 10000;
};

struct Decision {
  std::string criterion;
  Summary online, target;
  double statistic = 0;               // criterion-specific: t, mean difference, or bound gap
  std::optional<double> dof;          // welch, margin, paired
  std::optional<double> p_value;      // welch, margin, paired, bootstrap
  bool swap = false;
};

// Throws std::invalid_argument (message says what is wrong) for an unknown criterion, fewer than
// two returns on a side where the criterion needs a variance, unequal sizes for paired, or a
// missing/invalid range for bernstein. `rng` is used by bootstrap only.
Decision decide(const std::vector<double>& online, const std::vector<double>& target, const CriterionConfig& config,
                Rng& rng);

const std::vector<std::string>& criterion_names();

// The empirical Bernstein deviation (Maurer and Pontil 2009, Thm 4) for n samples in a range of
// width `span` with sample variance `variance`, at failure probability delta.
double bernstein_width(int n, double variance, double span, double delta);

}  // namespace rl::stats
