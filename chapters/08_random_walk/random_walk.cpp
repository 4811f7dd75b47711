// The bounded random walk's transition matrix, power iteration and simulation (chapter 08).
#include "08_random_walk/random_walk.hpp"

#include <cmath>
#include <stdexcept>

namespace ch08 {

std::vector<double> transition_matrix(double q, int bins) {
  if (!(q >= 0 && q <= 1) || bins < 1) throw std::invalid_argument("transition_matrix: q in [0, 1], bins >= 1");
  const auto n = static_cast<std::size_t>(bins);
  std::vector<double> p(n * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t up = std::min(k + 1, n - 1), down = k == 0 ? 0 : k - 1;  // projected back into range
    p[k * n + up] += q;
    p[k * n + down] += 1 - q;
  }
  return p;
}

PowerIteration stationary_power_iteration(double q, int bins, double tol, int max_iterations) {
  const std::vector<double> p = transition_matrix(q, bins);
  const auto n = static_cast<std::size_t>(bins);
  PowerIteration out;
  std::vector<double> pi(n, 1.0 / bins), next(n);
  for (int it = 1; it <= max_iterations; ++it) {
    out.iterations = it;
    std::fill(next.begin(), next.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) next[j] += pi[i] * p[i * n + j];
    out.last_change = 0;
    for (std::size_t j = 0; j < n; ++j) out.last_change += std::abs(next[j] - pi[j]);
    pi.swap(next);
    if (out.last_change < tol) break;
  }
  out.distribution = pi;
  return out;
}

std::vector<double> stationary_simulation(double q, int bins, std::int64_t steps, std::int64_t burn_in, rl::Rng& rng) {
  std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
  int k = 0;
  for (std::int64_t t = 0; t < burn_in + steps; ++t) {
    if (rng.uniform() < q) k = std::min(k + 1, bins - 1);
    else k = std::max(k - 1, 0);
    if (t >= burn_in) counts[static_cast<std::size_t>(k)] += 1;
  }
  for (auto& c : counts) c /= static_cast<double>(steps);
  return counts;
}

std::vector<double> paper_formula_as_printed(double q, int bins) {
  const double r = q / (1 - q);
  const double range_over_delta = bins - 1;  // (v_max - v_min) / Delta with v_min = 0, Delta = 1
  std::vector<double> p(static_cast<std::size_t>(bins));
  for (int k = 0; k < bins; ++k) p[static_cast<std::size_t>(k)] = std::pow(r, k) * (1 - r) / (1 - r * range_over_delta + 1);
  return p;
}

}  // namespace ch08
