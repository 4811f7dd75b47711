// The GEMM-only step of bench_td3_update: the TD3 step's matrix products without the rest, with
// Eigen, OpenBLAS or oneDNN (through nn::matmul), so the benchmark can measure the ceiling for the
// step's own shapes on each library.
#pragma once

#include <vector>

#include "td3_step.hpp"

namespace rl::bench {

// The step's products alone, on preallocated matrices, in the same proportions (the actor's on every
// `policy_frequency`-th call): the time a step would take if it were all matrix multiply.
class GemmStep {
 public:
  enum class Library { kEigen, kOpenblas, kOnednn };
  GemmStep(const std::vector<Gemm>& gemms, Library library);
  void run();

 private:
  struct Product {
    Gemm shape;
    nn::Matrix a, b, c;
  };
  std::vector<Product> products_;
  Library library_;
  long it_ = 0;
};

}  // namespace rl::bench
