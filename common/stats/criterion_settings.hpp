// The settings of a swap criterion, registered once for every program that runs one (chapter 09's
// ch09_conservative_td3 and the swaptest tool). Each setting's only doc is its --help text, here.
//
//   rl::stats::CriterionConfig c;
//   std::vector<double> range = {0.0, 0.0};
//   rl::stats::add_criterion_settings(cli, c, range);
//   cli.parse(argc, argv);
//   rl::stats::set_range(c, range);   // --range LO,HI into c.range_low and c.range_high
#pragma once

#include <vector>

#include "io/cli.hpp"
#include "stats/swap_test.hpp"

namespace rl::stats {

// --criterion, --confidence, --margin, --relative-margin, --range and --bootstrap-resamples.
void add_criterion_settings(rl::Cli& cli, CriterionConfig& c, std::vector<double>& range);

// After parsing: copies --range into the criterion; a range of other than two numbers is a UsageError.
void set_range(CriterionConfig& c, const std::vector<double>& range);

}  // namespace rl::stats
