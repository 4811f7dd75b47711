// The sbatch scripts and their submission.
#include "10_experiments/slurm.hpp"

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/process.hpp"

namespace ch10 {
namespace fs = std::filesystem;
namespace {

std::string sbatch_command(const SlurmOptions& o, const std::string& extra, const fs::path& script) {
  std::string cmd = "sbatch --parsable";
  if (!o.partition.empty()) cmd += " --partition=" + rl::shell_quote(o.partition);
  if (!o.account.empty()) cmd += " --account=" + rl::shell_quote(o.account);
  if (!o.time.empty()) cmd += " --time=" + rl::shell_quote(o.time);
  if (!o.mem.empty()) cmd += " --mem=" + rl::shell_quote(o.mem);
  for (const auto& a : o.sbatch_args) cmd.append(" ").append(rl::shell_quote(a));
  return cmd + extra + " " + rl::shell_quote(script.string());
}

// The job id sbatch --parsable printed ("1234" or "1234;cluster"), or empty.
std::string job_id(const std::string& text) {
  const auto end = text.find_first_of(";\n");
  const std::string id = text.substr(0, end);
  return !id.empty() && id.find_first_not_of("0123456789") == std::string::npos ? id : "";
}

}  // namespace

int submit_slurm(const std::string& experiment, const std::string& scale, std::size_t runs, const fs::path& root,
                 const fs::path& sweep, const SlurmOptions& o) {
  const fs::path dir = sweep / "slurm";
  fs::create_directories(dir);
  fs::create_directories(sweep / "logs");
  const fs::path ch10 = fs::absolute(root / "bin" / "ch10_experiments");
  const fs::path abs_root = fs::absolute(root), abs_sweep = fs::absolute(sweep);
  // The array task: the batch shell is what --signal=B: signals, so it passes SIGTERM on to exec,
  // which passes it on to the run. Exit 5 (a checkpoint, then stopped) requeues the task.
  const std::string array = fmt::format(
      R"(#!/bin/bash
#SBATCH --job-name=ch10-{0}-{1}
#SBATCH --output={2}/logs/slurm-%A_%a.out
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --signal=B:TERM@{3}
# Task i runs line i of {2}/plan.tsv (written by `ch10_experiments run`).
{4} exec {0} --scale {1} --out {5} --index "$SLURM_ARRAY_TASK_ID" &
child=$!
trap 'kill -TERM "$child" 2> /dev/null' TERM INT
wait "$child"
rc=$?
while kill -0 "$child" 2> /dev/null; do wait "$child"; rc=$?; done
if [ "$rc" -eq 5 ]; then
  scontrol requeue "${{SLURM_ARRAY_JOB_ID}}_${{SLURM_ARRAY_TASK_ID}}" || true
fi
exit "$rc"
)",
      experiment, scale, abs_sweep.string(), o.signal_seconds, ch10.string(), abs_root.string());
  const std::string collect = fmt::format(
      R"(#!/bin/bash
#SBATCH --job-name=ch10-{0}-{1}-collect
#SBATCH --output={2}/logs/slurm-collect-%j.out
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
exec {3} collect {0} --scale {1} --out {4}
)",
      experiment, scale, abs_sweep.string(), ch10.string(), abs_root.string());
  rl::write_file_atomic(dir / "array.sbatch", array);
  rl::write_file_atomic(dir / "collect.sbatch", collect);

  const std::string limit = o.max_parallel > 0 ? fmt::format("%{}", o.max_parallel) : "";
  const std::string submit_array =
      sbatch_command(o, fmt::format(" --array=0-{}{}", runs - 1, limit), dir / "array.sbatch");
  if (o.dry_run) {
    fmt::print(
        "{}\n{}\n", submit_array,
        sbatch_command(o, " --kill-on-invalid-dep=yes --dependency=afterok:ARRAY_JOB_ID", dir / "collect.sbatch"));
    fmt::print("(dry run: scripts written to {}; nothing submitted)\n", dir.string());
    return 0;
  }
  const rl::CommandOutput a = rl::run_command(submit_array);
  const std::string array_id = job_id(a.text);
  if (a.status != 0 || array_id.empty()) {
    fmt::print(stderr, "ch10_experiments: error: sbatch failed ({}): {}", a.status, a.text);
    return a.status ? a.status : 1;
  }
  // --kill-on-invalid-dep: if a task fails for good, the collect job is cancelled instead of waiting
  // forever (collect the partial sweep by hand; `status` says which run failed).
  const rl::CommandOutput c = rl::run_command(
      sbatch_command(o, " --kill-on-invalid-dep=yes --dependency=afterok:" + array_id, dir / "collect.sbatch"));
  const std::string collect_id = job_id(c.text);
  if (c.status != 0 || collect_id.empty()) {
    fmt::print(stderr, "ch10_experiments: error: sbatch of the collect job failed ({}): {}", c.status, c.text);
    return c.status ? c.status : 1;
  }
  rl::write_file_atomic(dir / "jobs.txt", fmt::format("array {}\ncollect {}\n", array_id, collect_id));
  fmt::print("submitted job array {} ({} tasks{}) and collect job {} (after the array succeeds)\n", array_id, runs,
             o.max_parallel > 0 ? fmt::format(", at most {} at once", o.max_parallel) : "", collect_id);
  return 0;
}

}  // namespace ch10
