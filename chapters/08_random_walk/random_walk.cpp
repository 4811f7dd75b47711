// The bounded random walk simulated, and the paper's formula as printed (chapter 08). The transition
// matrix and power iteration are exercises 8.2 and 8.3 (solutions/08_random_walk/chain.cpp).
#include "08_random_walk/random_walk.hpp"

#include <algorithm>
#include <cmath>

namespace ch08 {

std::vector<double> stationary_simulation(double q, int bins, std::int64_t steps, std::int64_t burn_in, rl::Rng& rng) {
  std::vector<double> counts(bins, 0.0);
  int k = 0;
  for (std::int64_t t = 0; t < burn_in + steps; ++t) {
    if (rng.uniform() < q) k = std::min(k + 1, bins - 1);
    else k = std::max(k - 1, 0);
    if (t >= burn_in) counts[k] += 1;
  }
  for (auto& c : counts) c /= static_cast<double>(steps);
  return counts;
}

std::vector<double> paper_formula_as_printed(double q, int bins) {
  const double r = q / (1 - q);
  const double range_over_delta = bins - 1;  // (v_max - v_min) / Delta with v_min = 0, Delta = 1
  std::vector<double> p(bins);
  for (int k = 0; k < bins; ++k)
    p[k] = std::pow(r, k) * (1 - r) / (1 - r * range_over_delta + 1);
  return p;
}

}  // namespace ch08
