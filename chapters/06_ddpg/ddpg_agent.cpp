// The DDPG agent: networks, optimisers and the critic step of Algorithm 4 (lines 8-9; Agent::train
// composes the rest).
#include "06_ddpg/ddpg.hpp"

#include "nn/params.hpp"
#include "tasks/mujoco_task.hpp"

namespace ch06 {

rl::nn::Mlp make_actor(int obs_dim, int act_dim, const std::vector<int>& hidden, const std::string& init,
                       rl::Rng& rng) {
  std::vector<int> sizes = {obs_dim};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(act_dim);
  rl::nn::Mlp actor(sizes, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh);
  if (init == "ddpg") actor.init_ddpg(rng);
  else actor.init_pytorch(rng);
  return actor;
}

void init_critic(Critic& critic, const std::string& init, rl::Rng& rng) {
  const auto nets = critic.nets();
  for (std::size_t i = 0; i < nets.size(); ++i) {
    // Only the net that ends in Q gets DDPG's small final layer.
    if (init == "ddpg" && i + 1 == nets.size()) nets[i]->init_ddpg(rng);
    else nets[i]->init_pytorch(rng);
  }
}

void checkpoint_critic(rl::CheckpointState& state, Critic& critic, CriticOptimizer* opt, const std::string& prefix) {
  const auto nets = critic.nets();
  for (std::size_t i = 0; i < nets.size(); ++i) {
    const std::string p = prefix + std::to_string(i) + ".";
    state.network(*nets[i], p);
    if (opt) state.adam(opt->adams[i], p);
  }
}

rl::nn::AdamConfig adam_config(double lr, double weight_decay) {
  rl::nn::AdamConfig c;
  c.learning_rate = lr;
  c.weight_decay = weight_decay;
  return c;
}

Ddpg::Ddpg(int obs_dim, int act_dim, const DdpgConfig& config, rl::Rng& init_rng)
    : config_(config),
      actor_(make_actor(obs_dim, act_dim, config.hidden, config.init, init_rng)),
      actor_target_(actor_),
      critic_(obs_dim, act_dim, config.hidden, config.action_layer),
      critic_target_(critic_),
      actor_opt_(actor_, adam_config(config.actor_learning_rate)),
      critic_opt_(critic_, adam_config(config.critic_learning_rate, config.critic_weight_decay)) {
  init_critic(critic_, config.init, init_rng);
  rl::nn::hard_copy(actor_target_, actor_);
  hard_copy(critic_target_, critic_);
}

TrainStats Ddpg::critic_step(const rl::Batch& b) {
  ++iterations_;
  TrainStats stats;
  // eq. (6.1): y = r + gamma (1 - terminated) Q_phi-(s', pi_theta-(s')).
  const rl::nn::MatrixMap next_a = actor_target_.forward(b.next_obs);
  const rl::nn::MatrixMap next_q = critic_target_.forward(b.next_obs, next_a);
  ddpg_target(b.rewards, b.terminated, b.truncated, next_q, config_.gamma, y_);
  // eq. (6.2): the critic regresses onto y.
  stats.critic_loss = critic_update(critic_, critic_opt_, b.obs, b.actions, y_, &stats.q_mean);
  return stats;
}

void Ddpg::checkpoint(rl::CheckpointState& state) {
  state.network(actor_, "actor.");
  state.adam(actor_opt_.adam, "actor.");
  state.network(actor_target_, "actor_target.");
  checkpoint_critic(state, critic_, &critic_opt_, "critic.");
  checkpoint_critic(state, critic_target_, nullptr, "critic_target.");
  state.i64("ddpg.iterations", iterations_);
  state.retired("ddpg.actor_target_polyak");  // a switch of earlier builds' checkpoints (format 2), read and dropped
}

std::unique_ptr<Ddpg> make_ddpg(const std::string& task, const DdpgConfig& config, std::uint64_t seed) {
  const auto probe = rl::make_task(task);
  rl::Rng init_rng = rl::Rng::stream(seed, "init");
  return std::make_unique<Ddpg>(probe->obs_dim(), probe->act_dim(), config, init_rng);
}

}  // namespace ch06
