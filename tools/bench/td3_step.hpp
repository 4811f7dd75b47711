// The TD3 training step that bench_td3_update times: chapter 07's own update (Agent::train on a
// ch07::Td3, sfujim/TD3's train()) on a fixed random batch, so the benchmark measures the update the
// training loop runs, not a copy of it. Also the list of its matrix products, for the GEMM limit.
#pragma once

#include <vector>

#include "07_td3/td3.hpp"
#include "rl/replay_buffer.hpp"

namespace rl::bench {

inline constexpr int kPolicyFrequency = 2;  // the actor is updated every second step

// One matrix product C (m x n) += op(A) op(B) with inner size k, run `per_step` times per step.
struct Gemm {
  long m, n, k;
  bool trans_a, trans_b;
  double per_step;
  double flops() const { return 2.0 * static_cast<double>(m) * static_cast<double>(n) * static_cast<double>(k); }
};

class Td3Step {
 public:
  // hidden: the sizes of both networks' hidden layers, e.g. {256, 256} (TD3) or {400, 300} (td3-2018).
  Td3Step(int obs, int act, std::vector<int> hidden, int batch, std::uint64_t seed);
  void run();                                   // one training step
  double flops_per_step() const;                // the products' FLOPs, averaged over the actor schedule
  const std::vector<Gemm>& gemms() const { return gemms_; }

 private:
  Rng rng_;
  ch07::Td3 agent_;
  Batch batch_;  // fixed random data: (obs x B), (act x B), (1 x B), (obs x B), (1 x B)
  std::vector<Gemm> gemms_;
};

}  // namespace rl::bench
