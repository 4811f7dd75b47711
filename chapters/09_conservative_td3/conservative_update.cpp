// Conservative TD3's gradient step, Algorithm 5's lines 8-10 on the base agent's parts (chapter 06's
// Agent), and the trust-region actor step (9.7).
#include "09_conservative_td3/conservative.hpp"

#include "nn/params.hpp"

namespace ch09 {

float trust_region_actor_update(rl::nn::Mlp& actor, ch06::ActorOptimizer& opt, ch06::Critic& critic,
                                rl::nn::Mlp& anchor, const ch06::Matrix& s, double lambda,
                                TrustRegionScratch& scratch) {
  const Eigen::Index batch = s.cols();
  const float inv_b = 1.0f / static_cast<float>(batch);
  auto target_a = rl::nn::columns(scratch.anchor, actor.out(), batch);
  target_a = anchor.forward(s);                                   // pi_theta-(s), held fixed
  const rl::nn::MatrixMap a = actor.forward(s);
  const rl::nn::MatrixMap q = critic.forward(s, a);
  const float distance = (a - target_a).squaredNorm() * inv_b;    // (1/B) sum ||pi(s) - pi_theta-(s)||^2
  const float loss = -q.mean() + static_cast<float>(lambda) * distance;
  rl::nn::MatrixMap dq = rl::nn::columns(opt.dq, 1, batch);
  dq.setConstant(-inv_b);
  auto da = rl::nn::columns(scratch.da, actor.out(), batch);
  da = critic.action_gradient(dq);                                // (6.3)'s part
  da += (2.0f * static_cast<float>(lambda) * inv_b) * (a - target_a);  // (9.7)'s new term
  actor.zero_grad();
  actor.backward(da);
  opt.adam.step(actor.parameters(), actor.gradients());
  return loss;
}

ch06::TrainStats ConservativeRule::train(const rl::Batch& b) {
  ch06::TrainStats stats = agent_.critic_step(b);  // line 8: y bootstraps from the target actor pi_theta-
  if (!agent_.actor_step_due()) return stats;      // TD3's delay (7.3)
  stats.actor_loss = config_.trust_region > 0       // line 9; with lambda > 0, the trust region (9.7)
                         ? trust_region_actor_update(agent_.actor(), agent_.actor_optimizer(), agent_.actor_critic(),
                                                     agent_.actor_target(), b.obs, config_.trust_region, scratch_)
                         : agent_.actor_step(b);
  stats.actor_updated = true;
  // (9.5): the target actor follows by Polyak averaging only before the first test; from then on,
  // only a swap moves it (after_evaluation).
  if (!testing_) rl::nn::polyak_update(agent_.actor_target(), agent_.actor(), agent_.tau());
  agent_.update_critic_targets();                  // line 10
  return stats;
}

}  // namespace ch09
