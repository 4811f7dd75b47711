// Chapter 03 solutions: the backward passes a learner writes, the Linear layer's (exercise 3.1)
// and ReLU's (exercise 3.2). Every deep RL chapter trains through these two functions.
#include <stdexcept>

#include "core/error.hpp"  // rl::exercise_not_implemented, used by the generated exercise stubs
#include "nn/activations.hpp"
#include "nn/linear.hpp"
#include "nn/matmul.hpp"

namespace rl::nn {

template <bool kWeights, bool kInput>
MatrixMap Linear::backward_impl(const ConstRef& dy) {
  if (dy.rows() != out_ || dy.cols() != batch_)
    throw std::invalid_argument("Linear::backward: dy must be (out x B) for the last forward's batch B");
  const ConstMatrixMap x = input();                        // (in x B), remembered by forward
  MatrixMap dx = columns(dx_, in_, kInput ? batch_ : 0);  // (in x B)
  // EXERCISE 3.1 BEGIN: the Linear layer's backward pass, eqs. (3.2)-(3.4)
  // HINT: with y = W x + b and dy = dL/dy (out x B): dW += dy x^T, db += dy summed over the batch, dx = W^T dy.
  // HINT: the weight gradients only if kWeights, dx only if kInput: `if constexpr (kWeights) { ... }`.
  // HINT: the products go through nn::matmul (nn/matmul.hpp): matmul(A, Op::kN, B, Op::kT, C, Accumulate::kYes)
  // HINT: is C += A B^T. Accumulate (+=) into dW() and db(); write (=) into dx. db: Eigen's dy.rowwise().sum().
  if constexpr (kWeights) {
    matmul(dy, Op::kN, x, Op::kT, dW(), Accumulate::kYes);  // eq. (3.3): dW += dy x^T
    db() += dy.rowwise().sum();                             // eq. (3.4)
  }
  if constexpr (kInput) matmul(W(), Op::kT, dy, Op::kN, dx);  // eq. (3.2): dx = W^T dy
  // EXERCISE 3.1 END
  return dx;
}

template MatrixMap Linear::backward_impl<true, true>(const ConstRef&);
template MatrixMap Linear::backward_impl<true, false>(const ConstRef&);
template MatrixMap Linear::backward_impl<false, true>(const ConstRef&);

void relu_backward(MatrixMap dy, const ConstRef& y) {
  // EXERCISE 3.2 BEGIN: ReLU's backward pass, eq. (3.5)
  // HINT: y = max(z, 0), so dL/dz = dL/dy where y > 0 and 0 elsewhere; overwrite dy in place.
  dy = (y.array() > 0.0f).select(dy, 0.0f);
  // EXERCISE 3.2 END
}

}  // namespace rl::nn
