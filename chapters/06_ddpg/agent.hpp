// What the off-policy training loop (train_loop.hpp) needs from an algorithm: an online and a target
// actor (separate networks, each evaluable on its own), the parts of one gradient step, and the state
// a checkpoint must save. DDPG (this chapter) and TD3 (chapter 07) implement the parts; train()
// composes them, the same for both:
//
//   critic_step(batch)                        the target y, then every critic regresses onto it  (6.1)-(6.2)
//   if actor_step_due():                      DDPG: every step; TD3: every d-th                  (7.3)
//     actor_step(batch)                       climb actor_critic()                               (6.3)
//     Polyak: target actor, every target critic                                                  (6.4)
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "06_ddpg/actor_critic.hpp"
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

// A critic and its target network.
struct CriticPair {
  Critic* online;
  Critic* target;
};

class Agent {
 public:
  Agent() = default;
  // Not copyable: an agent's critics() point at its own networks, which a copy would still name.
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;
  virtual ~Agent() = default;
  virtual rl::nn::Mlp& actor() = 0;         // pi_theta: obs -> action in [-1, 1]
  virtual rl::nn::Mlp& actor_target() = 0;  // pi_theta-

  // The parts of one gradient step (actions in [-1, 1]), in train()'s order. critic_step counts
  // the step and fills critic_loss and q_mean.
  virtual TrainStats critic_step(const rl::Batch& batch) = 0;
  virtual bool actor_step_due() const = 0;
  virtual Critic& actor_critic() = 0;            // the critic the actor climbs
  virtual ActorOptimizer& actor_optimizer() = 0;
  virtual std::span<const CriticPair> critics() = 0;
  virtual float tau() const = 0;                 // the Polyak rate of (6.4)

  virtual std::int64_t iterations() const = 0;  // gradient steps so far
  // Registers networks, optimisers, random streams and counters for checkpoints.
  virtual void checkpoint(rl::CheckpointState& state) = 0;

  // One gradient step of DDPG or TD3, as the header's pseudocode says. Exercise 6.3.
  TrainStats train(const rl::Batch& batch);
  // eq. (6.3): one step of the actor up actor_critic() on the batch's states; returns its loss.
  float actor_step(const rl::Batch& batch);
  // eq. (6.4) for the critics: every target critic follows its critic.
  void update_critic_targets();
};

}  // namespace ch06
