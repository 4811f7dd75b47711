// GemmStep: the step's products on preallocated matrices, with Eigen or cblas_sgemm.
#include "gemm_step.hpp"

#include <cblas.h>

#include "nn/matmul.hpp"

namespace rl::bench {

GemmStep::GemmStep(const std::vector<Gemm>& gemms, Library library) : library_(library) {
  for (const Gemm& g : gemms) {
    Product p{g, nn::Matrix::Random(g.trans_a ? g.k : g.m, g.trans_a ? g.m : g.k),
              nn::Matrix::Random(g.trans_b ? g.n : g.k, g.trans_b ? g.k : g.n), nn::Matrix::Zero(g.m, g.n)};
    products_.push_back(std::move(p));
  }
}

void GemmStep::run() {
  ++it_;
  for (Product& p : products_) {
    const Gemm& g = p.shape;
    // per_step 2 runs twice; a fraction runs on every kPolicyFrequency-th call (the actor's schedule).
    const int times = g.per_step >= 1 ? static_cast<int>(g.per_step) : (it_ % kPolicyFrequency == 0 ? 1 : 0);
    for (int t = 0; t < times; ++t) {
      if (library_ == Library::kOnednn) {
        nn::matmul(p.a, g.trans_a ? nn::Op::kT : nn::Op::kN, p.b, g.trans_b ? nn::Op::kT : nn::Op::kN,
                   nn::MatrixMap(p.c.data(), p.c.rows(), p.c.cols()), nn::Accumulate::kYes);
      } else if (library_ == Library::kOpenblas) {
        cblas_sgemm(CblasColMajor, g.trans_a ? CblasTrans : CblasNoTrans, g.trans_b ? CblasTrans : CblasNoTrans,
                    static_cast<int>(g.m), static_cast<int>(g.n), static_cast<int>(g.k), 1.0f, p.a.data(),
                    static_cast<int>(p.a.rows()), p.b.data(), static_cast<int>(p.b.rows()), 1.0f, p.c.data(),
                    static_cast<int>(p.c.rows()));
      } else if (g.trans_a) {
        p.c.noalias() += p.a.transpose() * p.b;
      } else if (g.trans_b) {
        p.c.noalias() += p.a * p.b.transpose();
      } else {
        p.c.noalias() += p.a * p.b;
      }
    }
  }
}

}  // namespace rl::bench
