// TD3's three changes to DDPG (chapter 07, eqs. (7.1)-(7.3)): exercises 7.1, 7.2, 7.3.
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

void clipped_double_q_target(const Matrix& rewards, const Matrix& terminated, const rl::nn::ConstRef& q1,
                             const rl::nn::ConstRef& q2, double gamma, Matrix& y) {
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

}  // namespace ch07
