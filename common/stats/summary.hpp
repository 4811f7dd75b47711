// The sample mean and standard deviation of a list of numbers: returns of evaluation episodes,
// lengths of training episodes. One definition for every chapter and tool that prints one.
//
//   const rl::stats::Summary s = rl::stats::summarize(returns);  // s.n, s.mean, s.std (ddof 1)
#pragma once

#include <span>

namespace rl::stats {

struct Summary {
  int n = 0;
  double mean = 0;  // 0 when n = 0
  double std = 0;   // sample standard deviation, ddof 1 (0 when n < 2)
};

// Two passes (the mean, then the squared deviations from it): no cancellation, unlike
// sum(x^2) - n mean^2. The mean is sum / n, summed left to right.
Summary summarize(std::span<const double> x);

}  // namespace rl::stats
