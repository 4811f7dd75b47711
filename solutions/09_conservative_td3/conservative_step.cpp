// The conservative update itself (chapter 09, eqs. (9.5)-(9.6)): exercise 9.2.
#include "09_conservative_td3/conservative.hpp"
#include "core/error.hpp"
#include "nn/params.hpp"

namespace ch09 {

Outcome conservative_step(bool swap, std::int64_t step, std::int64_t& last_change, std::int64_t max_steps_without_swap,
                          double param_noise, rl::nn::Mlp& actor, rl::nn::Mlp& actor_target, rl::Rng& noise_rng) {
  // EXERCISE 9.2 BEGIN: swap, keep, or escape, eqs. (9.5)-(9.6)
  // HINT: a swap is rl::nn::hard_copy(actor_target, actor): the target becomes the online actor.
  // HINT: the escape (only without a swap, and only if max_steps_without_swap > 0 and
  // HINT: step - last_change >= max_steps_without_swap): rl::nn::hard_copy(actor, actor_target), then
  // HINT: rl::nn::add_gaussian_noise(actor, param_noise, noise_rng). Both set last_change = step.
  if (swap) {
    rl::nn::hard_copy(actor_target, actor);  // eq. (9.5): theta- <- theta
    last_change = step;
    return Outcome::kSwap;
  }
  if (max_steps_without_swap > 0 && step - last_change >= max_steps_without_swap) {
    rl::nn::hard_copy(actor, actor_target);  // eq. (9.6): theta <- theta- + u, u ~ N(0, sigma^2)
    rl::nn::add_gaussian_noise(actor, param_noise, noise_rng);
    last_change = step;
    return Outcome::kEscape;
  }
  return Outcome::kKeep;
  // EXERCISE 9.2 END
}

}  // namespace ch09
