// Batched evaluation: N deterministic episodes of a policy on N copies of a task, in lockstep.
// Every step gathers the observations of the copies still running into one (obs_dim x live)
// matrix, calls the policy once on it (one batched forward pass), and steps the copies, spread
// over `threads` threads. Episode i starts from its own stream, drawn from the caller's stream
// before anything runs, so the results depend only on that stream and the policy, to the bit,
// whatever the thread count: the forward pass runs on the calling thread on the same columns,
// and a copy's step does not depend on which thread runs it.
//
//   rl::BatchEvaluator eval(*task, /*episodes=*/10, /*threads=*/1);
//   auto episodes = eval.run([&](auto obs, auto act) { act = actor_forward(obs); }, eval_rng);
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/thread_pool.hpp"
#include "random/rng.hpp"
#include "tasks/mujoco_task.hpp"

namespace rl {

struct EpisodeResult {
  double ret = 0;          // undiscounted return
  int length = 0;          // steps
  bool terminated = false; // false: the time limit ended it
  bool unstable = false;   // the simulation blew up (see mujoco_task.hpp)
};

// obs is (obs_dim x live), actions (act_dim x live), both column-major and contiguous; the policy
// writes one action per column. live shrinks as episodes end.
using BatchPolicy = std::function<void(Eigen::Map<const Eigen::MatrixXf> obs, Eigen::Map<Eigen::MatrixXf> actions)>;

// Receives every transition of an evaluation (for storing evaluation episodes in a replay buffer),
// called on the calling thread, copy by copy in a fixed order: deterministic.
using TransitionSink = std::function<void(const std::vector<double>& obs, std::span<const float> action, double reward,
                                          const std::vector<double>& next_obs, bool terminated, bool truncated)>;

class BatchEvaluator {
 public:
  BatchEvaluator(const MujocoTask& prototype, int episodes, int threads = 1);
  int episodes() const { return static_cast<int>(copies_.size()); }
  // Runs every episode to its end. `rng` gives one seed per episode (and nothing else).
  std::vector<EpisodeResult> run(const BatchPolicy& policy, Rng& rng, const TransitionSink* sink = nullptr);

 private:
  std::vector<std::unique_ptr<MujocoTask>> copies_;
  ThreadPool pool_;
  Eigen::MatrixXf obs_, actions_;  // (obs_dim x episodes), (act_dim x episodes)
};

}  // namespace rl
