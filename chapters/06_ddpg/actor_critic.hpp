// The pieces every actor-critic chapter shares, from DDPG on: a deterministic actor, a critic
// Q(s, a), and the two updates.
//
//   Critic critic(obs, act, {256, 256}, /*action_layer=*/0);   // action at the input (TD3's layout)
//   auto q = critic.forward(s, a);                               // (1 x B)
//   critic_update(critic, critic_opt, s, a, y);                  // eq. (6.2): MSE to the target y
//   actor_update(actor, actor_opt, critic, s);                   // eq. (6.3): climb Q(s, pi(s))
//
// Actions live in [-1, 1] (the actor ends in tanh); the training loop scales them by the task's
// max_action when it steps the task.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "nn/adam.hpp"
#include "nn/mlp.hpp"

namespace ch06 {

using rl::nn::Matrix;
using rl::nn::MatrixMap;

// Q(s, a) as an Mlp. With action_layer = 0 the action joins the state at the input,
// concat(s, a) -> hidden... -> 1 (TD3's layout). With action_layer = 1 it enters at the second
// layer, as in the original DDPG paper: s -> h1 (ReLU), concat(h1, a) -> hidden[1:] -> 1.
class Critic {
 public:
  Critic(int obs_dim, int act_dim, const std::vector<int>& hidden, int action_layer);
  Critic(const Critic& other);  // same architecture and parameters, fresh buffers
  Critic& operator=(const Critic&) = delete;

  // Q of each column: s (obs x B), a (act x B) -> (1 x B). Keeps what backward needs.
  MatrixMap forward(const Matrix& s, const rl::nn::ConstRef& a);
  // After forward: accumulates dLoss/dparams from dq = dLoss/dQ (1 x B).
  void backward(const rl::nn::ConstRef& dq);
  // After forward: dq * dQ/da, (act x B), without touching the parameter gradients. A view of
  // the critic's own buffer, valid until its next backward.
  rl::nn::ConstRef action_gradient(const rl::nn::ConstRef& dq);

  void zero_grad();
  // The networks that hold the parameters: one (action at the input) or two. (A span over a
  // member array: a training step allocates nothing.)
  std::span<rl::nn::Mlp* const> nets() { return {nets_.data(), count_}; }
  std::span<const rl::nn::Mlp* const> nets() const { return {const_nets_.data(), count_}; }
  int action_layer() const { return first_ ? 1 : 0; }

 private:
  int obs_dim_, act_dim_;
  std::unique_ptr<rl::nn::Mlp> first_;  // s -> h1, only when the action enters at layer 2
  rl::nn::Mlp head_;                    // (s or h1, a) -> Q
  Matrix input_;                        // the head's input, (in x B)
  void link();                          // fills nets_ and const_nets_
  std::array<rl::nn::Mlp*, 2> nets_{};
  std::array<const rl::nn::Mlp*, 2> const_nets_{};
  std::size_t count_ = 0;
};

// One Adam optimiser per network of a critic.
struct CriticOptimizer {
  CriticOptimizer(const Critic& critic, const rl::nn::AdamConfig& config);
  std::vector<rl::nn::Adam> adams;
  Matrix dq;  // scratch: dLoss/dQ, (1 x B)
};

// The actor's Adam optimiser, with the scratch its step needs (as CriticOptimizer for a critic).
struct ActorOptimizer {
  ActorOptimizer(const rl::nn::Mlp& actor, const rl::nn::AdamConfig& config);
  rl::nn::Adam adam;
  Matrix dq;  // scratch: dLoss/dQ, (1 x B)
};

// Copies and Polyak averages over every network of a critic.
void hard_copy(Critic& target, const Critic& online);
void polyak_update(Critic& target, const Critic& online, float tau);

// eq. (6.2): one gradient step on the mean squared error (1/B) sum (Q(s, a) - y)^2 (PyTorch's
// MSELoss). Returns the loss; `q_mean` (if given) receives the mean of Q(s, a) before the step.
float critic_update(Critic& critic, CriticOptimizer& opt, const Matrix& s, const Matrix& a, const Matrix& y,
                    float* q_mean = nullptr);

// eq. (6.3): one gradient step of the actor on -(1/B) sum Q(s, pi(s)), through `critic`.
// Returns that loss. Exercise 6.2.
float actor_update(rl::nn::Mlp& actor, ActorOptimizer& opt, Critic& critic, const Matrix& s);

}  // namespace ch06
