// A replay batch of B random transitions (uniform in [-1, 1], none terminated or truncated), for
// tests that take gradient steps.
#pragma once

#include "nn/params.hpp"
#include "rl/replay_buffer.hpp"

namespace rl_test {

inline rl::Batch random_batch(int obs, int act, int n, rl::Rng& rng) {
  rl::Batch b;
  b.obs = rl::nn::uniform_matrix(obs, n, rng, -1, 1);
  b.actions = rl::nn::uniform_matrix(act, n, rng, -1, 1);
  b.rewards = rl::nn::uniform_matrix(1, n, rng, -1, 1);
  b.next_obs = rl::nn::uniform_matrix(obs, n, rng, -1, 1);
  b.terminated = rl::nn::Matrix::Zero(1, n);
  b.truncated = rl::nn::Matrix::Zero(1, n);
  return b;
}

}  // namespace rl_test
