// Running a plan: a frozen copy of it and of the executables under ROOT, one run at a time
// (exec, what a Slurm array task calls) or N at a time on this machine (run_local), and the
// state of every run (status).
//
//   ROOT/bin/                        the chapter executables, copied, and REVISION (the build's commit)
//   ROOT/<experiment>/<scale>/
//     plan.json, plan.tsv            the plan, frozen at the first `run` (RUN_DIR<TAB>COMMAND)
//     logs/<run>.log                 the run's stdout and stderr, appended at each start
//     logs/<run>.exit                its last exit code; logs/<run>.running: "HOST PID" while it runs
//     <algorithm>/<task>/<variant>/seed<k>/   the run folders
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "10_experiments/experiment.hpp"

namespace ch10 {

// The folder of one experiment at one scale, and the files in it.
std::filesystem::path sweep_dir(const std::filesystem::path& root, const std::string& experiment,
                                const std::string& scale);
std::filesystem::path log_file(const std::filesystem::path& sweep, const Run& run, const std::string& ext);

// Copies the executables the plan needs into ROOT/bin (with REVISION) unless they are there, and
// writes plan.json and plan.tsv, or checks that the ones there are the same plan (rl::UsageError
// if not: a sweep cannot change midway). `bin` is where the executables are built.
void freeze(const std::vector<Run>& runs, const std::filesystem::path& root, const std::filesystem::path& sweep,
            const std::filesystem::path& bin);
std::vector<Run> read_frozen_plan(const std::filesystem::path& sweep);

// Runs one run: skips it if complete, resumes it if its folder holds a run, starts it otherwise;
// passes SIGTERM and SIGINT on to it. Returns the run's exit code (rl::ExitCode).
int exec_one(const Run& run, const std::filesystem::path& root, const std::filesystem::path& sweep, bool verbose);

// What the local pool runs.
struct LocalOptions {
  int jobs = 1;                          // runs at a time
  std::vector<std::uint64_t> seeds;      // only the runs of these seeds (empty: every seed)
  double hours = 0;                      // > 0: start a run only if, by its estimate, it ends within
  std::vector<double> estimate_seconds;  // this many hours of the pool's start (one estimate per run)
  bool selects(std::uint64_t seed) const {
    return seeds.empty() || std::find(seeds.begin(), seeds.end(), seed) != seeds.end();
  }
};

// Runs the unfinished runs that `o` selects, `o.jobs` at a time, in plan order (with `o.hours`: the
// first pending run that still fits). On SIGTERM or SIGINT: passes it on, starts nothing more,
// waits for the runs' checkpoints, and returns rl::kExitStopped. Otherwise returns 0 when every run
// it started is complete (finished or diverged), rl::kExitInternal if any failed. `left` is set to
// the number of unfinished runs it did not start.
int run_local(const std::vector<Run>& runs, const std::filesystem::path& root, const std::filesystem::path& sweep,
              const LocalOptions& o, std::size_t& left);

// Copies what a reader needs of every complete run (config.toml, config.json, summary.json and its
// CSV files; not the checkpoints) and the sweep's experiment.toml into the same layout under `to`
// (`to`/<experiment>/<scale>/...). A file there already with other bytes is refused (rl::UsageError):
// an exported run does not change. Returns the number of runs newly exported.
std::size_t export_runs(const std::vector<Run>& runs, const std::filesystem::path& root,
                        const std::filesystem::path& sweep, const std::filesystem::path& to);

// One run's state.
struct RunState {
  std::string state;   // done, diverged, running, stopped, failed, interrupted, pending
  std::string detail;  // e.g. "checkpoint at step 40000", "exit 2 (bad input): ..."
  std::int64_t steps_done = 0;
  double seconds = 0;  // a complete run's wall_seconds (summary.json): one core's time
};
RunState run_state(const Run& run, const std::filesystem::path& sweep);

// Prints one line per run and the totals (runs by state, steps, the complete runs' CPU-hours); returns 0.
int print_status(const std::vector<Run>& runs, const std::filesystem::path& sweep);

}  // namespace ch10
