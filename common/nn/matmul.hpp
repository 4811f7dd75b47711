// The network layer's one seam to a matrix library: every product of a Linear layer, forward and
// backward, is a call to matmul(). Two backends sit behind it:
//
//   Backend::kEigen   Eigen's own GEMM: the reference, what chapter 03 teaches.
//   Backend::kOnednn  oneDNN's JIT matmul kernels (the CPU library behind PyTorch's fast paths);
//                     tools/bench/README.md measures the two on the TD3 step.
// (nn/backend.hpp chooses between them.)
//
//   matmul(W, Op::kN, x, Op::kN, y);                         // y  = W x        (forward, eq. 3.1)
//   matmul(dy, Op::kN, x, Op::kT, dW, Accumulate::kYes);     // dW += dy x^T    (eq. 3.3)
//   matmul(W, Op::kT, dy, Op::kN, dx);                       // dx = W^T dy     (eq. 3.2)
//   linear_forward(W, b, x, y, Activation::kRelu);           // y = relu(W x + b), fused on oneDNN
//
// All matrices are column-major float, contiguous within a column (a Matrix, a Map, leftCols of
// one). The backend is one per process (nn/backend.hpp). A backend gives the same bits on every
// call for the same shapes, the same build and the same CPU instruction set; the two backends
// round differently.
// oneDNN builds one primitive per shape the first time it sees it and reuses it: a steady-state
// step allocates nothing. Products with a single row or column (the critic's output layer,
// acting on one observation) stay on Eigen under either backend: its matrix-vector kernels beat
// oneDNN's on them.
#pragma once

#include "nn/activations.hpp"
#include "nn/backend.hpp"
#include "nn/tensor.hpp"

namespace rl::nn {

enum class Op { kN, kT };                 // use the matrix as it is, or its transpose
enum class Accumulate { kNo, kYes };      // C = op(A) op(B), or C += op(A) op(B)

// C = op(A) op(B), or C += op(A) op(B). C must already have the product's shape.
void matmul(const ConstRef& A, Op op_a, const ConstRef& B, Op op_b, MatrixMap C,
            Accumulate acc = Accumulate::kNo);

// y = act(W x + b) for a Linear layer: W (out x in), b (out), x (in x B), y (out x B).
// On oneDNN the bias and a ReLU are fused into the product; on Eigen they are two more passes.
// act must be kIdentity or kRelu (tanh is applied by the caller).
void linear_forward(const ConstRef& W, const ConstVectorRef& b, const ConstRef& x, MatrixMap y,
                    Activation act = Activation::kIdentity);

}  // namespace rl::nn
