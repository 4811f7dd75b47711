// The critic network (action at the input or at the second layer) and its optimiser.
#include "06_ddpg/actor_critic.hpp"

#include "nn/params.hpp"

namespace ch06 {
namespace {

std::vector<int> head_sizes(int obs_dim, int act_dim, const std::vector<int>& hidden, int action_layer) {
  std::vector<int> sizes;
  if (action_layer == 0) {
    sizes.push_back(obs_dim + act_dim);
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  } else {
    sizes.push_back(hidden.at(0) + act_dim);
    sizes.insert(sizes.end(), hidden.begin() + 1, hidden.end());
  }
  sizes.push_back(1);
  return sizes;
}

}  // namespace

Critic::Critic(int obs_dim, int act_dim, const std::vector<int>& hidden, int action_layer)
    : obs_dim_(obs_dim),
      act_dim_(act_dim),
      first_(action_layer == 1 ? std::make_unique<rl::nn::Mlp>(std::vector<int>{obs_dim, hidden.at(0)},
                                                               rl::nn::Activation::kRelu, rl::nn::Activation::kRelu)
                               : nullptr),
      head_(head_sizes(obs_dim, act_dim, hidden, action_layer)) {
  if (action_layer != 0 && action_layer != 1) throw std::invalid_argument("Critic: action_layer must be 0 or 1");
  if (action_layer == 1 && hidden.size() < 2)
    throw std::invalid_argument("Critic: the action can enter at the second layer only with two hidden layers or more");
  link();
}

void Critic::link() {
  count_ = 0;
  if (first_) nets_[count_++] = first_.get();
  nets_[count_++] = &head_;
  for (std::size_t i = 0; i < count_; ++i) const_nets_[i] = nets_[i];
}

Critic::Critic(const Critic& other)
    : obs_dim_(other.obs_dim_),
      act_dim_(other.act_dim_),
      first_(other.first_ ? std::make_unique<rl::nn::Mlp>(*other.first_) : nullptr),
      head_(other.head_) {
  link();
}

MatrixMap Critic::forward(const Matrix& s, const rl::nn::ConstRef& a) {
  const Eigen::Index batch = s.cols();
  if (first_) {
    const MatrixMap h1 = first_->forward(s);
    auto in = rl::nn::columns(input_, h1.rows() + act_dim_, batch);
    in.topRows(h1.rows()) = h1;
    in.bottomRows(act_dim_) = a;
  } else {
    auto in = rl::nn::columns(input_, obs_dim_ + act_dim_, batch);
    in.topRows(obs_dim_) = s;
    in.bottomRows(act_dim_) = a;
  }
  return head_.forward(rl::nn::MatrixMap(input_.data(), input_.rows(), batch));
}

void Critic::backward(const rl::nn::ConstRef& dq) {
  if (!first_) {
    head_.backward(dq);
    return;
  }
  const MatrixMap d_in = head_.backward_with_input(dq);
  first_->backward(d_in.topRows(d_in.rows() - act_dim_));
}

rl::nn::ConstRef Critic::action_gradient(const rl::nn::ConstRef& dq) {
  const MatrixMap d_in = head_.backward_input_only(dq);
  return d_in.bottomRows(act_dim_);  // the action rows of dQ/d(input)
}

void Critic::zero_grad() {
  for (auto* net : nets()) net->zero_grad();
}

CriticOptimizer::CriticOptimizer(const Critic& critic, const rl::nn::AdamConfig& config) {
  for (const auto* net : critic.nets()) adams.emplace_back(net->parameters().size(), config);
}

ActorOptimizer::ActorOptimizer(const rl::nn::Mlp& actor, const rl::nn::AdamConfig& config)
    : adam(actor.parameters().size(), config) {}

void hard_copy(Critic& target, const Critic& online) {
  const auto t = target.nets();
  const auto o = online.nets();
  for (std::size_t i = 0; i < t.size(); ++i) rl::nn::hard_copy(*t[i], *o[i]);
}

void polyak_update(Critic& target, const Critic& online, float tau) {
  const auto t = target.nets();
  const auto o = online.nets();
  for (std::size_t i = 0; i < t.size(); ++i) rl::nn::polyak_update(*t[i], *o[i], tau);
}

float critic_update(Critic& critic, CriticOptimizer& opt, const Matrix& s, const Matrix& a, const Matrix& y,
                    float* q_mean) {
  const MatrixMap q = critic.forward(s, a);
  if (q_mean) *q_mean = q.mean();
  // d/dQ of (1/B) sum (Q - y)^2 is (2/B)(Q - y).
  const float inv_b = 1.0f / static_cast<float>(q.cols());
  auto d = rl::nn::columns(opt.dq, 1, q.cols());
  d = (2.0f * inv_b) * (q - y);
  const float loss = (q - y).squaredNorm() * inv_b;
  critic.zero_grad();
  critic.backward(d);
  const auto nets = critic.nets();
  for (std::size_t i = 0; i < nets.size(); ++i) opt.adams[i].step(nets[i]->parameters(), nets[i]->gradients());
  return loss;
}

}  // namespace ch06
