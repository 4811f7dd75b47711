// Mlp: building the layers over the flat buffers, initialisation, forward and the backward variants.
#include "nn/mlp.hpp"

#include <cmath>
#include <stdexcept>

namespace rl::nn {
namespace {
// Points `m` at another buffer. (Assigning one Map to another copies the coefficients instead.)
void reseat(MatrixMap& m, const MatrixMap& other) { new (&m) MatrixMap(other); }
}  // namespace

Mlp::Mlp(std::vector<int> sizes, Activation hidden, Activation output)
    : sizes_(std::move(sizes)), hidden_(hidden), output_(output) {
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: need at least an input and an output size");
  for (int s : sizes_)
    if (s <= 0) throw std::invalid_argument("Mlp: layer sizes must be positive");
  Eigen::Index total = 0;
  for (std::size_t i = 0; i + 1 < sizes_.size(); ++i) total += Linear::parameter_count(sizes_[i], sizes_[i + 1]);
  params_ = Vector::Zero(total);
  grads_ = Vector::Zero(total);
  build();
}

Mlp::Mlp(const Mlp& other) : sizes_(other.sizes_), hidden_(other.hidden_), output_(other.output_),
                             params_(other.params_), grads_(other.grads_) {
  build();
}

void Mlp::build() {
  layers_.clear();
  Eigen::Index offset = 0;
  for (std::size_t i = 0; i + 1 < sizes_.size(); ++i) {
    layers_.emplace_back(sizes_[i], sizes_[i + 1], params_.data() + offset, grads_.data() + offset);
    offset += Linear::parameter_count(sizes_[i], sizes_[i + 1]);
  }
}

void Mlp::init_pytorch(Rng& rng) {
  for (auto& l : layers_) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(l.in()));
    l.init_uniform(rng, bound, bound);
  }
}

void Mlp::init_ddpg(Rng& rng, float final_bound) {
  init_pytorch(rng);
  layers_.back().init_uniform(rng, final_bound, final_bound);
}

MatrixMap Mlp::forward_from_first(MatrixMap h) {
  activation_forward(unfused_after(0), h);
  for (std::size_t i = 1; i < layers_.size(); ++i) {
    reseat(h, layers_[i].forward(h, fused_after(i)));
    activation_forward(unfused_after(i), h);
  }
  return h;
}

template <bool kWeights, bool kInput>
MatrixMap Mlp::backward_impl(const ConstRef& dy) {
  if (dy.rows() != out()) throw std::invalid_argument("Mlp::backward: dy has the wrong number of rows");
  MatrixMap g = columns(dout_, out(), dy.cols());
  g = dy;
  for (std::size_t i = layers_.size(); i-- > 0;) {
    Linear& l = layers_[i];
    activation_backward(activation_after(i), g, l.output());  // through the activation, in place
    if (i == 0 && !kInput) {
      l.backward_params_only(g);
      break;
    }
    if constexpr (kWeights) reseat(g, l.backward(g));
    else reseat(g, l.backward_input_only(g));
  }
  return g;
}

void Mlp::backward(const ConstRef& dy) { backward_impl<true, false>(dy); }
MatrixMap Mlp::backward_with_input(const ConstRef& dy) { return backward_impl<true, true>(dy); }
MatrixMap Mlp::backward_input_only(const ConstRef& dy) { return backward_impl<false, true>(dy); }

}  // namespace rl::nn
