// ch10_experiments: the paper's experiments at any scale, on this machine or a Slurm cluster.
//
//   ch10_experiments list
//   ch10_experiments plan EXPERIMENT --scale smoke|here|paper [--out ROOT] [--estimate]
//   ch10_experiments run EXPERIMENT --scale S [--backend local|slurm] [--jobs N] [--out ROOT] ...
//   ch10_experiments status EXPERIMENT --scale S [--out ROOT]
//   ch10_experiments collect EXPERIMENT --scale S [--out ROOT]
//   ch10_experiments exec EXPERIMENT --scale S --index I [--out ROOT]   (one run: a Slurm array task)
//   ch10_experiments export EXPERIMENT --scale S [--out ROOT] --to DIR   (the complete runs' files, to commit)
//   ch10_experiments power [--seeds N] [--trials T]                      (the power of the claims' rule)
//
// See README.md in this folder and docs/interfaces.md.
#include <unistd.h>

#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "10_experiments/claims.hpp"
#include "10_experiments/collect.hpp"
#include "10_experiments/estimate.hpp"
#include "10_experiments/experiment.hpp"
#include "10_experiments/runner.hpp"
#include "10_experiments/slurm.hpp"
#include "core/error.hpp"
#include "io/cli.hpp"

namespace fs = std::filesystem;

namespace {

// The folder this program lives in: the chapter executables are built beside it.
fs::path own_folder() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : self.parent_path();
}

// The experiment a sweep folder was frozen with, if any, else the one in experiments/.
ch10::Experiment experiment_for(const std::string& name, const fs::path& sweep) {
  if (fs::exists(sweep / "experiment.toml")) {
    ch10::Experiment e = ch10::load_experiment_file(sweep / "experiment.toml");
    e.name = name;
    return e;
  }
  return ch10::load_experiment(name);
}

struct Common {
  std::string experiment, scale;
  fs::path root = "runs/ch10";
};

void add_common(CLI::App* app, Common& c) {
  app->add_option("experiment", c.experiment, "experiment name (see `list`)")->required();
  app->add_option("--scale", c.scale, "smoke, here or paper")->required()->check(CLI::IsMember(ch10::scale_names()));
  app->add_option("--out", c.root, "the sweeps' root folder")->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  return rl::run_main("ch10_experiments", [&] {
    CLI::App app("The paper's experiments (chapter 10): plan, run, watch and collect sweeps of runs",
                 "ch10_experiments");
    app.require_subcommand(1);
    app.get_formatter()->column_width(30);

    CLI::App* list = app.add_subcommand("list", "the experiments and what each produces");

    Common c;  // EXPERIMENT, --scale and --out: every subcommand but list has them (one is parsed)

    bool estimate = false;
    CLI::App* plan = app.add_subcommand("plan", "one line per run: RUN_DIR<TAB>COMMAND, seed-major");
    add_common(plan, c);
    plan->add_flag("--estimate", estimate, "CPU-hours per run and in total, from the measured throughput table");

    std::string backend = "local";
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    ch10::SlurmOptions slurm;
    CLI::App* run =
        app.add_subcommand("run", "run the unfinished runs here (local) or submit them as a job array (slurm)");
    add_common(run, c);
    run->add_option("--backend", backend, "local (this machine) or slurm (sbatch)")
        ->check(CLI::IsMember({"local", "slurm"}))
        ->capture_default_str();
    run->add_option("--jobs", jobs, "local: runs at a time (default: the number of cores)")->check(CLI::Range(1, 1024))
        ->capture_default_str();
    run->add_option("--max-parallel", slurm.max_parallel, "slurm: at most this many array tasks at once (%T)")
        ->check(CLI::Range(0, 100000));
    run->add_option("--partition", slurm.partition, "slurm: sbatch --partition");
    run->add_option("--account", slurm.account, "slurm: sbatch --account");
    run->add_option("--time", slurm.time, "slurm: sbatch --time, each task's limit (e.g. 4:00:00)");
    run->add_option("--mem", slurm.mem, "slurm: sbatch --mem, per task (e.g. 4G)");
    run->add_option("--sbatch-option", slurm.sbatch_args, "slurm: another sbatch option, verbatim (repeatable)")
        ->allow_extra_args(false);
    run->add_option("--signal-seconds", slurm.signal_seconds, "slurm: SIGTERM this long before the time limit")
        ->check(CLI::Range(1, 65535))->capture_default_str();
    ch10::LocalOptions local;
    run->add_option("--seeds", local.seeds, "local: only the runs of these seeds (e.g. --seeds 1 2)");
    run->add_option("--hours", local.hours,
                    "local: start a run only if, by its estimate (plan --estimate), it ends within this many hours")
        ->check(CLI::PositiveNumber);
    run->add_flag(
        "--dry-run", slurm.dry_run,
        "check every run's settings and print what would run (slurm: also write the scripts and print the sbatch "
        "commands); run and submit nothing");

    CLI::App* status =
        app.add_subcommand("status", "each run: done, diverged, running, stopped, failed, interrupted or pending");
    add_common(status, c);

    CLI::App* collect =
        app.add_subcommand("collect", "the experiment's tables, figures and results.json from its runs");
    add_common(collect, c);

    fs::path export_to;
    CLI::App* export_cmd = app.add_subcommand(
        "export", "copy the complete runs' configs, summaries and CSV files (no checkpoints) to another root");
    add_common(export_cmd, c);
    export_cmd->add_option("--to", export_to, "the root to copy into, e.g. figures/data/ch10")->required();

    int power_seeds = 5, power_trials = 2000;
    CLI::App* power = app.add_subcommand(
        "power", "how often the claims' rule says \"reproduced\" for a true effect of d standard deviations");
    power->add_option("--seeds", power_seeds, "seeds per algorithm")->check(CLI::Range(2, 100))->capture_default_str();
    power->add_option("--trials", power_trials, "simulated experiments per effect")->check(CLI::Range(10, 1000000))
        ->capture_default_str();

    std::size_t index = 0;
    CLI::App* exec = app.add_subcommand("exec", "run line INDEX of a frozen plan (what a Slurm array task calls)");
    add_common(exec, c);
    exec->add_option("--index", index, "the plan's line, from 0")->required();

    rl::parse_app(app, argc, argv);

    if (*list) {
      for (const auto& name : ch10::experiment_names()) {
        const ch10::Experiment e = ch10::load_experiment(name);
        std::string scales;
        for (const auto& [s, _] : e.scales) scales += (scales.empty() ? "" : ", ") + s;
        fmt::print("{:<10} {}\n{:<10} regenerates: {}; scales: {}\n", name, e.title, "", e.paper, scales);
      }
      return 0;
    }
    if (*power) {
      fmt::print("{}", ch10::power_table(power_seeds, power_trials, 1));
      return 0;
    }
    const auto sweep = ch10::sweep_dir(c.root, c.experiment, c.scale);
    if (*exec) {
      const auto runs = ch10::read_frozen_plan(sweep);
      if (index >= runs.size())
        throw rl::UsageError(fmt::format("--index {}: the plan has {} runs; allowed: 0 to {}", index, runs.size(),
                                         runs.size() - 1));
      const int code = ch10::exec_one(runs[index], c.root, sweep, true);
      // A diverged run is complete: a result, not a failure (the collect job must still run).
      return code == rl::kExitDiverged ? rl::kExitFinished : code;
    }
    const auto e = experiment_for(c.experiment, sweep);
    if (*collect) return ch10::collect(e, c.scale, c.root);
    const auto runs = ch10::plan(e, c.scale, c.root);
    if (*status) return ch10::print_status(runs, sweep);
    if (*export_cmd) {
      const std::size_t n = ch10::export_runs(runs, c.root, sweep, export_to);
      fmt::print("exported {} runs to {}\n", n, (export_to / fs::relative(sweep, c.root)).string());
      return 0;
    }
    if (*plan) {
      if (estimate) return ch10::print_estimate(runs, own_folder());
      for (const auto& r : runs) fmt::print("{}\t{}\n", r.dir.string(), r.command());
      return 0;
    }
    // run: every setting checked by the executables themselves before anything runs or is written.
    for (const auto& r : runs) ch10::dry_run(r, own_folder());
    if (backend == "local" && slurm.dry_run) {
      for (const auto& r : runs)
        if (!fs::exists(r.dir / "summary.json") && local.selects(r.seed))
          fmt::print("{}\t{}\n", r.dir.string(), r.command());
      fmt::print("(dry run: the runs above would run; nothing was written)\n");
      return 0;
    }
    ch10::freeze(runs, c.root, sweep, own_folder());
    if (!fs::exists(sweep / "experiment.toml"))
      fs::copy_file(ch10::experiments_dir() / (c.experiment + ".toml"), sweep / "experiment.toml");
    if (backend == "slurm") return ch10::submit_slurm(c.experiment, c.scale, runs.size(), c.root, sweep, slurm);
    local.jobs = jobs;
    if (local.hours > 0)
      for (const auto& est : ch10::estimate(runs, own_folder())) local.estimate_seconds.push_back(est.seconds);
    std::size_t left = 0;
    const int code = ch10::run_local(runs, c.root, sweep, local, left);
    if (code != rl::kExitFinished) return code;
    if (left > 0) {
      fmt::print("{} runs are left; `status` lists them (collect by hand for a partial sweep)\n", left);
      return 0;
    }
    return ch10::collect(e, c.scale, c.root);
  });
}
