// TD3's three changes to DDPG (chapter 07, eqs. (7.1)-(7.3)): exercises 7.1, 7.2, 7.3; and TD3's
// critic step, which puts (7.1) and (7.2) together: exercise 7.4.
#include "07_td3/td3.hpp"

#include "core/error.hpp"

namespace ch07 {

void smoothed_target_action(const rl::nn::ConstRef& target_action, const rl::nn::ConstRef& noise, double noise_clip,
                            Matrix& out) {
  out.resize(target_action.rows(), target_action.cols());
  // EXERCISE 7.1 BEGIN: target policy smoothing, eq. (7.1)
  // HINT: clip the noise to [-noise_clip, noise_clip] first, add it to the target action, then clip
  // HINT: the sum to the action bounds [-1, 1]: cwiseMax(low).cwiseMin(high) clips element-wise.
  const float c = static_cast<float>(noise_clip);
  out = (target_action + noise.cwiseMax(-c).cwiseMin(c)).cwiseMax(-1.0f).cwiseMin(1.0f);
  // EXERCISE 7.1 END
}

void clipped_double_q_target(const Matrix& rewards, const Matrix& terminated, [[maybe_unused]] const Matrix& truncated,
                             const rl::nn::ConstRef& q1, const rl::nn::ConstRef& q2, double gamma, Matrix& y) {
  y.resize(1, rewards.cols());
  // EXERCISE 7.2 BEGIN: the clipped double-Q target, eq. (7.2)
  // HINT: as DDPG's target (6.1), with the element-wise minimum of the two target critics,
  // HINT: q1.array().min(q2.array()), in place of the single next Q.
  const float g = static_cast<float>(gamma);
  y = rewards.array() + g * (1.0f - terminated.array()) * q1.array().min(q2.array());
  // EXERCISE 7.2 END
}

bool policy_update_due(std::int64_t iteration, int policy_frequency) {
  // EXERCISE 7.3 BEGIN: the delayed update schedule, eq. (7.3)
  // HINT: with d = policy_frequency, steps d, 2d, 3d, ... update the actor (iteration counts from 1).
  return iteration % policy_frequency == 0;
  // EXERCISE 7.3 END
}

ch06::TrainStats Td3::critic_step(const rl::Batch& b) {
  ++iterations_;
  ch06::TrainStats stats;
  const Eigen::Index batch = b.obs.cols(), act = b.actions.rows();
  // EXERCISE 7.4 BEGIN: TD3's critic step: smoothed target action (7.1), clipped double-Q target (7.2), both critics
  // HINT: y comes from the target networks only: the target actor at s', smoothed with fresh noise,
  // HINT: then both target critics at (s', a'). Both online critics then regress onto that same y.
  // HINT: draw_target_noise(act, batch) fills noise_ (its first batch columns); actor_target_.forward
  // HINT: gives pi_theta-(s'); smoothed_target_action(..., config_.noise_clip, next_a_) is (7.1).
  // HINT: critic1_target_ and critic2_target_ at (b.next_obs, next_a_), then clipped_double_q_target
  // HINT: into y_ (7.2). ch06::critic_update for critic1_ (with &stats.q_mean) and critic2_, each with
  // HINT: its own optimiser; stats.critic_loss is the mean of the two losses.
  draw_target_noise(act, batch);
  const rl::nn::MatrixMap target_a = actor_target_.forward(b.next_obs);
  smoothed_target_action(target_a, noise_.leftCols(batch), config_.noise_clip, next_a_);  // (7.1)
  const rl::nn::MatrixMap q1 = critic1_target_.forward(b.next_obs, next_a_);
  const rl::nn::MatrixMap q2 = critic2_target_.forward(b.next_obs, next_a_);
  clipped_double_q_target(b.rewards, b.terminated, b.truncated, q1, q2, config_.base.gamma, y_);  // (7.2)
  const float loss1 = ch06::critic_update(critic1_, critic1_opt_, b.obs, b.actions, y_, &stats.q_mean);
  const float loss2 = ch06::critic_update(critic2_, critic2_opt_, b.obs, b.actions, y_);
  stats.critic_loss = 0.5f * (loss1 + loss2);
  // EXERCISE 7.4 END
  return stats;
}

}  // namespace ch07
