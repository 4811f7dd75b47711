// The replay buffer of DQN, DDPG, TD3 and Conservative TD3: a preallocated ring of transitions
// (s, a, r, s', terminated, truncated), sampled uniformly with replacement. Terminated and
// truncated are stored separately: the TD target bootstraps through a time-limit end
// (truncated) and not through a true termination. Discrete actions are stored as one float.
//
//   ReplayBuffer buffer(obs_dim, act_dim, capacity);       // all memory allocated here, once
//   buffer.add(obs, action, reward, next_obs, terminated, truncated);
//   buffer.sample(256, rng, batch);                        // batch.obs is (obs_dim x 256), ...
#pragma once

#include <cstdint>
#include <vector>

#include "nn/serialize.hpp"
#include "nn/tensor.hpp"
#include "random/rng.hpp"

namespace rl {

class CheckpointState;

// A sampled minibatch, one transition per column. Sized by sample(); reused without allocation.
struct Batch {
  nn::Matrix obs;         // (obs_dim x B)
  nn::Matrix actions;     // (act_dim x B)
  nn::Matrix rewards;     // (1 x B)
  nn::Matrix next_obs;    // (obs_dim x B)
  nn::Matrix terminated;  // (1 x B), 1 where the episode truly ended
  nn::Matrix truncated;   // (1 x B), 1 where a time limit ended it
  std::vector<std::int64_t> indices;  // buffer positions of the columns (prioritized replay updates them)
};

class ReplayBuffer {
 public:
  ReplayBuffer(int obs_dim, int act_dim, std::int64_t capacity);

  // Appends one transition, overwriting the oldest once the buffer is full. `obs` and `next_obs`
  // have obs_dim entries, `action` act_dim. Throws std::invalid_argument for wrong sizes.
  void add(const float* obs, const float* action, float reward, const float* next_obs, bool terminated,
           bool truncated);
  template <class Obs, class Act>
  void add(const Obs& obs, const Act& action, float reward, const Obs& next_obs, bool terminated, bool truncated) {
    check_sizes(static_cast<std::int64_t>(obs.size()), static_cast<std::int64_t>(action.size()),
                static_cast<std::int64_t>(next_obs.size()));
    add(obs.data(), action.data(), reward, next_obs.data(), terminated, truncated);
  }

  // B transitions drawn uniformly with replacement from those stored. Throws std::logic_error if
  // the buffer is empty.
  void sample(int batch_size, Rng& rng, Batch& out) const;
  // Copies the transitions at `indices` into `out` (the sampling step of prioritized replay).
  void gather(const std::vector<std::int64_t>& indices, Batch& out) const;

  std::int64_t size() const { return size_; }
  std::int64_t capacity() const { return capacity_; }
  std::int64_t next_index() const { return next_; }  // where the next add() writes
  int obs_dim() const { return obs_dim_; }
  // For checkpoints: the stored columns [0, size()) as named tensors (to save, or to load into
  // after restore_extent has set the size the saved file holds).
  std::vector<nn::NamedTensor> tensors();
  void restore_extent(std::int64_t size, std::int64_t next);
  // Registers the ring's extent ("replay.size", "replay.next") for the loop's checkpoints; the
  // transitions themselves go to their own file (tensors()), loaded after the extent is restored.
  void checkpoint(CheckpointState& checkpoint);
  int act_dim() const { return act_dim_; }

 private:
  void check_sizes(std::int64_t obs, std::int64_t act, std::int64_t next_obs) const;
  int obs_dim_, act_dim_;
  std::int64_t capacity_, size_ = 0, next_ = 0;
  nn::Matrix obs_, actions_, rewards_, next_obs_, terminated_, truncated_;  // one column per slot
};

}  // namespace rl
