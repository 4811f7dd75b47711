// The bounded random walk of Proposition 1 (chapter 08): a policy's value moves one bin up with
// probability q (the swap test picked a better policy) and one bin down otherwise, projected back
// into the bins {0, 1, ..., K} (bin k is the value v_min + k Delta). Its stationary distribution
// three ways: the closed form (8.2), power iteration of the transition matrix (8.1), simulation.
#pragma once

#include <cstdint>
#include <vector>

#include "random/rng.hpp"

namespace ch08 {

// eq. (8.2), corrected (errata 4): P(k) = r^k (1 - r) / (1 - r^(K+1)) with r = q / (1 - q), and
// uniform when r = 1. K + 1 = bins values; q in [0, 1] (q = 1: all mass on the top bin; q = 0: on
// the bottom). Must not overflow for large K. Exercise 8.1.
std::vector<double> stationary_closed_form(double q, int bins);

// eq. (8.1): the (bins x bins) transition matrix, row = from, column = to, row-major.
std::vector<double> transition_matrix(double q, int bins);

// pi <- pi P from the uniform distribution until the L1 change is below tol (or max_iterations).
struct PowerIteration {
  std::vector<double> distribution;
  int iterations = 0;
  double last_change = 0;  // L1 norm of the last update
};
PowerIteration stationary_power_iteration(double q, int bins, double tol = 1e-14, int max_iterations = 10000000);

// The fraction of `steps` steps (after `burn_in`) the walk spends in each bin, started in bin 0.
std::vector<double> stationary_simulation(double q, int bins, std::int64_t steps, std::int64_t burn_in, rl::Rng& rng);

// The paper's printed formula, for comparison: r^x (1 - r) / (1 - r (v_max - v_min) / Delta + 1)
// with x the value itself (here x = k, v_min = 0, Delta = 1). It is not a distribution.
std::vector<double> paper_formula_as_printed(double q, int bins);

}  // namespace ch08
