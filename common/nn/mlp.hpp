// A multilayer perceptron: Linear layers with an activation after each hidden layer and an
// optional one after the output. All parameters (and their gradients) sit in one flat buffer, in
// layer order, W then b for each layer; Adam, Polyak averaging, copies, noise and checkpoints
// work on that buffer.
//
//   Mlp critic({obs + act, 256, 256, 1});                    // ReLU hidden, identity output
//   Mlp actor({obs, 256, 256, act}, Activation::kRelu, Activation::kTanh);
//   actor.init_pytorch(rng);
//   auto y = actor.forward(x);   // x (obs x B) -> y (act x B); x must stay unchanged until backward
//   actor.zero_grad(); actor.backward(dy);                   // accumulates gradients
#pragma once

#include <vector>

#include "nn/activations.hpp"
#include "nn/linear.hpp"
#include "random/rng.hpp"

namespace rl::nn {

class Mlp {
 public:
  explicit Mlp(std::vector<int> sizes, Activation hidden = Activation::kRelu,
               Activation output = Activation::kIdentity);
  Mlp(const Mlp& other);             // same architecture and parameters, fresh buffers
  Mlp& operator=(const Mlp&) = delete;
  Mlp(Mlp&&) noexcept = default;     // the flat buffers move, so the layers' views stay valid

  const std::vector<int>& sizes() const { return sizes_; }
  int in() const { return sizes_.front(); }
  int out() const { return sizes_.back(); }
  std::size_t depth() const { return layers_.size(); }
  Activation hidden_activation() const { return hidden_; }
  Activation output_activation() const { return output_; }
  Linear& layer(std::size_t i) { return layers_[i]; }
  const Linear& layer(std::size_t i) const { return layers_[i]; }

  Vector& parameters() { return params_; }
  const Vector& parameters() const { return params_; }
  Vector& gradients() { return grads_; }
  const Vector& gradients() const { return grads_; }

  // PyTorch's default nn.Linear initialisation: W and b uniform in +-1/sqrt(fan_in) (the TD3 reference).
  void init_pytorch(Rng& rng);
  // DDPG (Lillicrap et al. 2015): the same for hidden layers, the final layer uniform in +-final_bound.
  void init_ddpg(Rng& rng, float final_bound = 3e-3f);

  // (out x B). x must be stored data that outlives backward (see Linear::forward).
  template <class Derived>
  MatrixMap forward(const Eigen::MatrixBase<Derived>& x) {
    MatrixMap h = layers_[0].forward(x, fused_after(0));
    return forward_from_first(h);
  }
  MatrixMap forward(Matrix&& x) = delete;  // a temporary Matrix dies before backward reads it
  // Backward from dy = dL/dy (out x B). Accumulates every layer's gradients.
  void backward(const ConstRef& dy);
  // The same, and returns dL/dx (in x B).
  MatrixMap backward_with_input(const ConstRef& dy);
  // Only dL/dx (in x B), no weight gradients: what the actor update needs from the critic.
  MatrixMap backward_input_only(const ConstRef& dy);
  void zero_grad() { grads_.setZero(); }

 private:
  void build();
  MatrixMap forward_from_first(MatrixMap h);
  template <bool kWeights, bool kInput>
  MatrixMap backward_impl(const ConstRef& dy);
  Activation activation_after(std::size_t i) const { return i + 1 < layers_.size() ? hidden_ : output_; }
  // A ReLU runs inside the layer's product (Linear::forward); tanh runs after it.
  Activation fused_after(std::size_t i) const {
    return activation_after(i) == Activation::kRelu ? Activation::kRelu : Activation::kIdentity;
  }
  Activation unfused_after(std::size_t i) const {
    return activation_after(i) == Activation::kRelu ? Activation::kIdentity : activation_after(i);
  }

  std::vector<int> sizes_;
  Activation hidden_, output_;
  Vector params_, grads_;
  std::vector<Linear> layers_;
  Matrix dout_;  // (out x capacity) the output gradient, modified in place by the output activation
};

}  // namespace rl::nn
