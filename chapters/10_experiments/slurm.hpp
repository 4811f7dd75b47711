// Submitting a plan to Slurm: one job array whose task i runs line i of the frozen plan (through
// `ch10_experiments exec`, which resumes a run that has a checkpoint), and a collect job that
// waits for the array with --dependency=afterok.
//
// Preemption: the array is submitted with --requeue and --signal=B:TERM@SECONDS, so Slurm sends
// SIGTERM to the task's batch shell that long before its time limit; the shell passes it on, the
// run writes a checkpoint and exits 5, and the task requeues itself; `scontrol requeue` and
// preemption send SIGTERM the same way. A requeued task continues from the checkpoint.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "10_experiments/experiment.hpp"

namespace ch10 {

struct SlurmOptions {
  int max_parallel = 0;                     // the array's %T (0: no limit)
  std::string partition, account, time, mem;  // passed to sbatch when not empty
  std::vector<std::string> sbatch_args;     // more sbatch options, verbatim
  int signal_seconds = 120;                 // SIGTERM this long before the time limit
  bool dry_run = false;                     // write the scripts, print the sbatch commands, submit nothing
};

// Writes SWEEP/slurm/{array,collect}.sbatch and submits them (or, with dry_run, prints the
// commands). Returns 0, or the failing sbatch's exit code with its message on stderr.
int submit_slurm(const std::string& experiment, const std::string& scale, std::size_t runs,
                 const std::filesystem::path& root, const std::filesystem::path& sweep, const SlurmOptions& options);

}  // namespace ch10
