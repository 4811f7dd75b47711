// What the off-policy training loop (train_loop.hpp) needs from an algorithm: an online actor and
// a target actor (separate networks, each evaluable on its own), one gradient step on a batch, and
// the state a checkpoint must save. DDPG (this chapter) and TD3 (chapter 07) implement it;
// Conservative TD3 (chapter 09) wraps TD3's.
#pragma once

#include <cstdint>
#include <string>

#include "io/checkpoint_state.hpp"
#include "nn/mlp.hpp"
#include "rl/replay_buffer.hpp"

namespace ch06 {

struct TrainStats {
  float critic_loss = 0;     // the critics' mean squared TD error (averaged over twin critics)
  float q_mean = 0;          // mean Q1(s, a) over the batch
  float actor_loss = 0;      // -mean Q(s, pi(s)), when the actor was updated
  bool actor_updated = false;
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual rl::nn::Mlp& actor() = 0;         // pi_theta: obs -> action in [-1, 1]
  virtual rl::nn::Mlp& actor_target() = 0;  // pi_theta-
  // One gradient step on a batch (actions in [-1, 1]).
  virtual TrainStats train(const rl::Batch& batch) = 0;
  virtual std::int64_t iterations() const = 0;  // gradient steps so far
  // Registers networks, optimisers, random streams and counters for checkpoints.
  virtual void checkpoint(rl::CheckpointState& state) = 0;
  // Chapter 09: whether train() Polyak-averages the target actor (true for DDPG and TD3; the
  // conservative rule turns it off after the warm-up), and the trust-region weight lambda of
  // lambda * ||pi(s) - pi_target(s)||^2 in the actor loss (0: none).
  virtual void set_actor_target_polyak(bool on) = 0;
  virtual void set_trust_region(double lambda) = 0;
  // Hard-copies every critic into its target (chapter 09's --swap-critic: Appendix D's "critic
  // updated periodically too", at every swap; the Polyak averaging of the critics goes on).
  virtual void copy_critics_to_targets() = 0;
};

}  // namespace ch06
