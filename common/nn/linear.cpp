// Linear: initialisation and forward (the backward passes are exercise 3.1, in solutions/03_neural_networks/).
#include "nn/linear.hpp"

#include "nn/matmul.hpp"

#include <stdexcept>

namespace rl::nn {

Linear::Linear(int in, int out, float* params, float* grads) : in_(in), out_(out), params_(params), grads_(grads) {}

void Linear::init_uniform(Rng& rng, float weight_bound, float bias_bound) {
  const double wb = static_cast<double>(weight_bound), bb = static_cast<double>(bias_bound);
  MatrixMap w = W();
  for (Eigen::Index j = 0; j < w.cols(); ++j)  // column-major order, so the draw order is fixed
    for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = static_cast<float>(rng.uniform(-wb, wb));
  VectorMap bias = b();
  for (Eigen::Index i = 0; i < bias.size(); ++i) bias(i) = static_cast<float>(rng.uniform(-bb, bb));
}

MatrixMap Linear::forward_contiguous(const float* x, Eigen::Index rows, Eigen::Index cols, Eigen::Index outer_stride,
                                     Eigen::Index inner_stride, Activation fused) {
  if (fused != Activation::kIdentity && fused != Activation::kRelu)
    throw std::invalid_argument("Linear::forward: only ReLU can be fused into the product");
  if (rows != in_) throw std::invalid_argument("Linear::forward: input has the wrong number of rows");
  if (inner_stride != 1 || (cols > 1 && outer_stride != rows))
    throw std::invalid_argument("Linear::forward: input must be contiguous and column-major (not a row block or a "
                                "transpose); copy it into a Matrix first");
  x_ = x;
  batch_ = cols;
  MatrixMap y = columns(y_, out_, batch_);
  linear_forward(W(), b(), input(), y, fused);  // eq. (3.1): y = W x + b, then `fused`
  return y;
}

}  // namespace rl::nn
