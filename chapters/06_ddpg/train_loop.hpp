// The off-policy training loop of DDPG and the chapters built on it: act, store, learn, evaluate, checkpoint.
//
//   for step = 1 .. total_timesteps:
//     a = uniform in [-1, 1]^n               while step <= random_steps           (act)
//       = clip(pi(s) + noise, -1, 1)         after                                 (act)
//     s', r, terminated, truncated = task.step(max_action * a)                     (step)
//     buffer.add(s, a, r, s', terminated)    a time-limit end bootstraps            (store)
//     one gradient step per environment step once step > learning_starts,         (learn)
//       or, with train_schedule = episode, episode_length steps at each episode's end
//     every eval_freq steps: eval_episodes deterministic episodes of the online   (evaluate)
//       actor and of the target actor, on their own task copies and streams
//     every checkpoint_freq steps: save everything needed to continue bit for bit (checkpoint)
//     at each step of save_actors_at: both actors, to watch them later                (keep)
//     with keep_best: the target actor of the best evaluation so far, in best/       (evaluate)
//     on SIGTERM or SIGINT: a checkpoint, then exit code 5 (rl::kExitStopped)
//
// With report_episodes > eval_episodes, each evaluation runs report_episodes episodes per actor
// (all in evaluations.csv, the reported curve); LoopHooks::after_evaluation receives the first eval_episodes.
// A NaN or infinity in an observation, a critic loss or an actor's parameters ends the run as
// diverged (unless --no-check-finite): no evaluation or checkpoint after it, the outputs so far and
// summary.json ("diverged": what, where) are written, the last good checkpoints are kept, and the
// program exits with code 4 (rl::kExitDiverged).
//
// Outputs (docs/interfaces.md): episodes.csv, evaluations.csv, losses.csv, summary.json, and
// checkpoints/step_<N>/ (not committed). A run killed at any moment continues with --resume from
// its latest checkpoint; its CSV files then equal an uninterrupted run's, byte for byte.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "06_ddpg/agent.hpp"
#include "io/cli.hpp"
#include "io/run_folder.hpp"
#include "nn/backend.hpp"
#include "rl/evaluation.hpp"

namespace ch06 {

// The choices of two settings, parsed once from their names (add_loop_settings).
enum class Exploration { kGaussian, kOu };
enum class TrainSchedule { kStep, kEpisode };

// The loop's settings. Each one's documentation is its --help text, in add_loop_settings
// (train_loop.cpp): one doc per setting.
struct LoopConfig {
  std::string task = "Hopper";
  std::int64_t total_timesteps = 1000000;
  std::int64_t random_steps = 10000;
  std::int64_t learning_starts = 10000;
  std::int64_t buffer_size = 1000000;
  int batch_size = 256;
  Exploration exploration = Exploration::kGaussian;
  double exploration_noise = 0.1;
  double ou_theta = 0.15;
  double ou_sigma = 0.2;
  TrainSchedule train_schedule = TrainSchedule::kStep;
  bool timeout_terminal = false;
  bool contact_forces = true;
  std::int64_t eval_freq = 5000;
  int eval_episodes = 10;
  int report_episodes = 0;
  bool eval_target = true;
  int eval_threads = 1;
  bool paired_evaluation = false;
  bool eval_in_budget = false;
  bool store_eval = false;
  std::int64_t checkpoint_freq = 50000;
  int log_losses_every = 1000;
  std::string backend = rl::nn::kDefaultBackend;
  bool check_finite = true;
  std::vector<std::int64_t> save_actors_at;
  bool keep_best = false;
};

// The replay buffer's capacity: buffer_size, or fewer if the run cannot store that many: its
// training steps, plus with store_eval (and not eval_in_budget, which counts them in the steps)
// every evaluation episode at the time limit, so that none evicts training data early.
std::int64_t replay_capacity(const LoopConfig& cfg, int max_episode_steps);

// Registers the loop's settings on the command line (flag names from docs/interfaces.md).
void add_loop_settings(rl::Cli& cli, LoopConfig& cfg);

// What a caller may add to the loop, each piece optional; DDPG and TD3 leave them all empty.
struct LoopHooks {
  // Which actor collects (true: the target actor), asked at every reset with the episode number,
  // or, with collect_every_step, before every step with the step number.
  std::function<bool(std::int64_t episode_or_step)> collect_with_target;
  bool collect_every_step = false;
  // One gradient step in place of agent.train(batch).
  std::function<TrainStats(const rl::Batch& batch)> train;
  // After each evaluation, with both actors' returns (target empty if not evaluated).
  std::function<void(std::int64_t step, const std::vector<rl::EpisodeResult>& online,
                     const std::vector<rl::EpisodeResult>& target)> after_evaluation;
  // Extra state for checkpoints, and extra lines for summary.json.
  std::function<void(rl::CheckpointState&)> checkpoint;
  std::function<void(nlohmann::json&)> summary;
  // Extra files to write beside the CSVs at every checkpoint and at the end (name, text).
  std::function<std::vector<std::pair<std::string, std::string>>()> files;
  std::function<void(const std::string& name, const std::string& text)> restore_file;
};

// Runs (or, with run.resume, continues) the loop in `folder`. `algo` names the algorithm in
// progress lines and summary.json.
void train(const LoopConfig& cfg, Agent& agent, const rl::RunFolder& folder, const rl::RunOptions& run,
           const std::string& algo, const LoopHooks& hooks = {});

// Checks the loop's settings against each other and the task; throws rl::UsageError.
void check_loop_config(const LoopConfig& cfg);

}  // namespace ch06
