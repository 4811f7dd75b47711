// The parts of the off-policy loop, for train_loop.cpp: the loop's state, its random streams, and
// Loop, one method per step of the pseudocode in train_loop.hpp. Callers use train() (train_loop.hpp).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "06_ddpg/agent.hpp"
#include "06_ddpg/train_loop.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/checkpoint_state.hpp"
#include "io/csv.hpp"
#include "io/run_folder.hpp"
#include "random/rng.hpp"
#include "rl/evaluation.hpp"
#include "rl/replay_buffer.hpp"
#include "tasks/mujoco_task.hpp"

namespace ch06 {

// The loop's own counters and running values, all of them in the checkpoint ("loop.*").
struct LoopState {
  std::int64_t step = 0, episode = 0, episode_length = 0, checkpoints = 0, resumes = 0, eval_steps = 0;
  double episode_return = 0, seconds = 0, last_online_mean = 0, last_target_mean = 0, best_online_mean = -1e300;
  double last_actor_loss = 0;            // the latest actor step's loss (it holds between TD3's delayed steps)
  bool collecting_with_target = false;   // which actor plays the training episode in progress
  std::vector<double> ou;                // the Ornstein-Uhlenbeck noise, one entry per action dimension

  void checkpoint(rl::CheckpointState& state) {
    state.i64("loop.step", step);
    state.i64("loop.episode", episode);
    state.i64("loop.episode_length", episode_length);
    state.i64("loop.checkpoints", checkpoints);
    state.i64("loop.resumes", resumes);
    state.i64("loop.eval_steps", eval_steps);
    state.f64("loop.episode_return", episode_return);
    state.f64("loop.seconds", seconds);
    state.f64("loop.last_online_mean", last_online_mean);
    state.f64("loop.last_target_mean", last_target_mean);
    state.f64("loop.best_online_mean", best_online_mean);
    state.f64("loop.last_actor_loss", last_actor_loss);
    state.boolean("loop.collecting_with_target", collecting_with_target);
    state.f64s("loop.ou", ou);
  }
};

// Independent streams (common/random/rng.hpp): every consumer has its own.
struct Streams {
  rl::Rng exploration, replay, env, evaluation;
  explicit Streams(std::uint64_t seed)
      : exploration(rl::Rng::stream(seed, "exploration")), replay(rl::Rng::stream(seed, "replay")),
        env(rl::Rng::stream(seed, "env")), evaluation(rl::Rng::stream(seed, "evaluation")) {}
  void checkpoint(rl::CheckpointState& state) {
    state.rng("exploration", exploration);
    state.rng("replay", replay);
    state.rng("env", env);
    state.rng("evaluation", evaluation);
  }
};

// One run of the loop: its task, buffer, streams, tables and state, and one method per step of the
// pseudocode in train_loop.hpp. train() (train_loop.cpp) is the loop itself.
class Loop {
 public:
  Loop(const LoopConfig& cfg, Agent& agent, const rl::RunFolder& folder, const rl::RunOptions& run,
       const LoopHooks& hooks);
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;

  const LoopState& state() const { return s_; }
  const std::string& diverged() const { return diverged_; }
  // The budget: environment steps of training, plus evaluation steps with --eval-in-budget.
  bool budget_left() const { return s_.step + (cfg_.eval_in_budget ? s_.eval_steps : 0) < cfg_.total_timesteps; }
  bool evaluation_due() const { return s_.step % cfg_.eval_freq == 0; }
  bool checkpoint_due() const { return s_.step % cfg_.checkpoint_freq == 0 && budget_left(); }
  // One gradient step per environment step once past learning_starts (train_schedule = step).
  bool learning_due() const { return cfg_.train_schedule == TrainSchedule::kStep && s_.step > cfg_.learning_starts; }
  bool keep_due() const {
    return std::find(cfg_.save_actors_at.begin(), cfg_.save_actors_at.end(), s_.step) != cfg_.save_actors_at.end();
  }

  bool resume();
  void start_episode();
  void act();
  rl::StepResult step();
  void store(const rl::StepResult& r);
  void learn(std::int64_t iterations);
  void end_episode(const rl::StepResult& r);
  void check_actors();
  void evaluate();
  void write_checkpoint();
  void keep_actors() const;
  void finish(const std::string& algo);

 private:
  using Clock = std::chrono::steady_clock;
  void keep_best() const;
  std::vector<rl::EpisodeResult> evaluate_actor(rl::nn::Mlp& actor, rl::Rng& rng);
  void save_outputs(const std::filesystem::path& dir) const;
  double elapsed() const { return s_.seconds + std::chrono::duration<double>(Clock::now() - start_).count(); }

  const LoopConfig& cfg_;
  Agent& agent_;
  const rl::RunFolder& folder_;
  const rl::RunOptions& run_;
  const LoopHooks& hooks_;
  std::unique_ptr<rl::MujocoTask> task_;
  const int obs_dim_, act_dim_;
  const std::vector<double> max_action_;
  rl::BatchEvaluator evaluator_;
  Streams rng_;
  rl::ReplayBuffer buffer_;
  rl::Batch batch_;
  rl::CsvTable episodes_{{"step", "episode", "actor", "return", "length", "terminated"}};
  rl::CsvTable evaluations_{{"step", "actor", "episode", "return", "length"}};
  rl::CsvTable losses_{{"step", "critic_loss", "actor_loss", "q_mean", "gradient_step"}};
  LoopState s_;
  rl::CheckpointState checkpoint_;
  const rl::CheckpointFolder checkpoints_;  // the newest two, each with its manifest
  const Clock::time_point start_ = Clock::now();
  // Time inside the updates and inside the evaluations in this process, for the loop's overhead
  // (summary.json; not checkpointed: wall times are the one thing a resume does not reproduce).
  double update_seconds_ = 0, eval_seconds_ = 0;
  // The step in progress: its observation (as the buffer and the networks take it), action, next observation.
  rl::nn::Matrix obs_column_;
  std::vector<float> obs_f_, action_, next_obs_f_;
  std::vector<double> env_action_;
  std::vector<float> sink_obs_, sink_next_, sink_action_;
  rl::TransitionSink sink_;  // evaluation steps: counted, and stored with --store-eval
  std::string diverged_;     // why the run diverged, or empty
  const std::int64_t poison_at_;  // for tests: RL_TEST_POISON_OBSERVATION_AT (train_loop.cpp)
};

}  // namespace ch06
