// plan --estimate: CPU-hours per run, from each run's full settings (the executable's --dry-run)
// and a committed table of measured throughput (throughput.toml, written by scripts/throughput.sh).
//
//   seconds = total_timesteps / train[network][task]                      (act, store, learn)
//           + evaluations * actors * episodes * 1000 / evaluate[task]      (evaluate)
//
// with evaluations = total_timesteps / eval_freq + 1, actors = 2 with eval_target (else 1) and
// episodes = max(eval_episodes, report_episodes). Every evaluation episode is counted at the time
// limit of 1,000 steps, so the estimate is an upper bound; shorter episodes (a falling Hopper)
// make the runs faster. A network the table has not measured (a smoke run's) takes the slowest
// measured network's rate on its task, again an upper bound for a smaller network.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "10_experiments/experiment.hpp"

namespace ch10 {

// The full settings of a run (its config.toml as `key -> value text`), from `EXECUTABLE ARGS
// --dry-run` in `bin`, run once per distinct setting list. A setting the executable refuses (a typo
// in an experiment file) is an rl::UsageError naming the run and the executable's message.
std::map<std::string, std::string> dry_run(const Run& run, const std::filesystem::path& bin);

struct Estimate {
  double seconds = 0;
  double train_seconds = 0, eval_seconds = 0;
};

// The estimate of every run (runs the executables in `bin` with --dry-run, once per distinct
// setting list). Throws rl::UsageError when the table has no measurement for a run's network or task.
std::vector<Estimate> estimate(const std::vector<Run>& runs, const std::filesystem::path& bin);

// Prints DIR<TAB>CPU-hours per run and the totals; returns 0.
int print_estimate(const std::vector<Run>& runs, const std::filesystem::path& bin);

}  // namespace ch10
