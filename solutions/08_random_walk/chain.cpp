// The bounded random walk as a Markov chain (chapter 08): its transition matrix (8.1) and the
// stationary distribution by power iteration, the closed form's independent check.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "08_random_walk/random_walk.hpp"
#include "core/error.hpp"

namespace ch08 {

std::vector<double> transition_matrix(double q, int bins) {
  if (!(q >= 0 && q <= 1) || bins < 1) throw std::invalid_argument("transition_matrix: q in [0, 1], bins >= 1");
  const auto n = static_cast<std::size_t>(bins);
  std::vector<double> p(n * n, 0.0);
  // EXERCISE 8.2 BEGIN: the transition matrix of the walk, eq. (8.1)
  // HINT: row k is where bin k goes: up one bin with probability q, down one with 1 - q.
  // HINT: the walk cannot leave {0, ..., K}: at the top, "up" stays in K; at the bottom, "down" stays in 0.
  // HINT: entry (k, j) is p[k * n + j]; add (+=) both moves, so that at an end they merge on the diagonal.
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t up = std::min(k + 1, n - 1), down = k == 0 ? 0 : k - 1;  // projected back into range
    p[k * n + up] += q;
    p[k * n + down] += 1 - q;
  }
  // EXERCISE 8.2 END
  return p;
}

PowerIteration stationary_power_iteration(double q, int bins, double tol, int max_iterations) {
  const std::vector<double> p = transition_matrix(q, bins);
  const auto n = static_cast<std::size_t>(bins);
  PowerIteration out;
  std::vector<double> pi(n, 1.0 / bins), next(n);
  // EXERCISE 8.3 BEGIN: the stationary distribution by power iteration, pi <- pi P
  // HINT: pi is a row vector: next(j) = sum over i of pi(i) P(i, j), one pass over the matrix per iteration.
  // HINT: the change of an iteration is the L1 norm sum_j |next(j) - pi(j)|; stop after the first one below tol.
  // HINT: count every iteration in out.iterations (stopping or not), keep the last change in out.last_change.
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
  // EXERCISE 8.3 END
  out.distribution = pi;
  return out;
}

}  // namespace ch08
