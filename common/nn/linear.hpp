// Linear layer y = W x + b (eq. 3.1 of chapter 03). W is (out x in), b is (out), x is (in x B).
// The parameters live in a flat buffer owned by the Mlp (so Adam, Polyak averaging, copies and
// checkpoints are single loops); the layer holds views into it and its own activation buffers.
//
//   y  = forward(x)              remembers x (a view: x must stay unchanged until backward)
//   y  = forward(x, kRelu)       y = relu(W x + b) in one pass (fused on oneDNN; see nn/matmul.hpp)
//   dx = backward(dy)            dW += dy x^T, db += dy 1, returns dx = W^T dy      (exercise 3.1)
//   backward_params_only(dy)     the same without dx (the first layer needs none)
//   dx = backward_input_only(dy) only dx = W^T dy: no weight gradients (the critic in the actor update)
#pragma once

#include "nn/activations.hpp"
#include "nn/tensor.hpp"
#include "random/rng.hpp"

namespace rl::nn {

class Linear {
 public:
  // `params` and `grads` point at in*out + out floats each: W (column-major), then b.
  Linear(int in, int out, float* params, float* grads);

  int in() const { return in_; }
  int out() const { return out_; }
  static Eigen::Index parameter_count(int in, int out) { return static_cast<Eigen::Index>(in) * out + out; }

  MatrixMap W() { return MatrixMap(params_, out_, in_); }
  ConstMatrixMap W() const { return ConstMatrixMap(params_, out_, in_); }
  VectorMap b() { return VectorMap(params_ + in_ * out_, out_); }
  ConstVectorMap b() const { return ConstVectorMap(params_ + in_ * out_, out_); }
  MatrixMap dW() { return MatrixMap(grads_, out_, in_); }
  VectorMap db() { return VectorMap(grads_ + in_ * out_, out_); }

  // Weights and biases uniform in [-bound, bound]: PyTorch's default for nn.Linear uses
  // bound = 1 / sqrt(in) for both (kaiming_uniform with a = sqrt(5) reduces to that).
  void init_uniform(Rng& rng, float weight_bound, float bias_bound);

  // forward keeps a pointer to x for backward, so x must be stored data that outlives the
  // backward call: a Matrix, a Map or leftCols of one (checked: contiguous, column-major), never an
  // expression or a temporary (refused at compile time: Eigen::Ref would copy those into a
  // temporary that is gone by the time backward reads it).
  // `fused` (kIdentity or kRelu) is applied to the output as part of the product.
  template <class Derived>
  MatrixMap forward(const Eigen::MatrixBase<Derived>& x, Activation fused = Activation::kIdentity) {
    static_assert(static_cast<bool>(Derived::Flags & Eigen::DirectAccessBit),
                  "Linear::forward needs stored data (a Matrix or a Map), not an expression");
    return forward_contiguous(x.derived().data(), x.rows(), x.cols(), x.derived().outerStride(),
                              x.derived().innerStride(), fused);
  }
  MatrixMap forward(Matrix&& x, Activation fused = Activation::kIdentity) = delete;  // a temporary dies before backward
  MatrixMap backward(const ConstRef& dy) { return backward_impl<true, true>(dy); }               // (in x B)
  void backward_params_only(const ConstRef& dy) { backward_impl<true, false>(dy); }
  MatrixMap backward_input_only(const ConstRef& dy) { return backward_impl<false, true>(dy); }  // (in x B)

  MatrixMap output() { return MatrixMap(y_.data(), out_, batch_); }  // the last forward's y

 private:
  MatrixMap forward_contiguous(const float* x, Eigen::Index rows, Eigen::Index cols, Eigen::Index outer_stride,
                               Eigen::Index inner_stride, Activation fused);
  // The three backward variants in one: weight gradients if kWeights, dx if kInput. Exercise 3.1.
  template <bool kWeights, bool kInput>
  MatrixMap backward_impl(const ConstRef& dy);
  ConstMatrixMap input() const { return ConstMatrixMap(x_, in_, batch_); }
  int in_, out_;
  float* params_;
  float* grads_;
  Matrix y_;                  // (out x capacity) output buffer
  Matrix dx_;                 // (in x capacity) input-gradient buffer
  const float* x_ = nullptr;  // the last forward's input (not owned)
  Eigen::Index batch_ = 0;    // its number of columns
};

}  // namespace rl::nn
