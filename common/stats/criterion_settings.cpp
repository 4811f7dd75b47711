// The swap criterion's settings, one doc each (criterion_settings.hpp).
#include "stats/criterion_settings.hpp"

#include "core/error.hpp"

namespace rl::stats {

void add_criterion_settings(rl::Cli& cli, CriterionConfig& c, std::vector<double>& range) {
  cli.setting("--criterion", c.name, "swap criterion (see chapter 09's table of criteria)")
      ->check(rl::one_of(criterion_names()));
  cli.setting("--confidence", c.confidence, "1 - delta: the confidence a swap needs")
      ->check(rl::in_range(0, 1, rl::kOpen));
  cli.setting("--margin", c.margin, "margin criterion: eps (absolute; relative with --relative-margin)")
      ->check(rl::in_range(0, 1e12));
  cli.flag_setting("--relative-margin", c.relative_margin, "margin: eps = margin * |target mean|");
  cli.setting("--range", range, "bernstein: the returns' range LO,HI (or LO HI)");
  cli.setting("--bootstrap-resamples", c.bootstrap_resamples, "bootstrap: resamples")
      ->check(rl::in_range(1, 10000000));
}

void set_range(CriterionConfig& c, const std::vector<double>& range) {
  if (range.size() != 2) throw rl::UsageError("--range: needs two numbers LO,HI");
  c.range_low = range[0];
  c.range_high = range[1];
}

}  // namespace rl::stats
