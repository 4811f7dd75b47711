// ch05_mujoco_tasks: a tour of the paper's six MuJoCo tasks. For each task it prints the sizes,
// the action bounds and the time step, plays uniform random actions for --episodes episodes (the
// baseline every learning curve starts from), splits the returns into their reward terms, counts
// terminations against time-limit truncations, and plays one episode of zero actions from the
// reference pose. Writes baselines.csv, episodes.csv and summary.json. See README.md here.
#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "io/progress.hpp"
#include "io/run_folder.hpp"
#include "stats/summary.hpp"
#include "tasks/mujoco_task.hpp"

namespace {

// The program's settings. Each one's doc is its --help text, where main() registers it.
struct Config {
  std::string task = "all";
  int episodes = 100;
  bool contact_forces = true;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    Config cfg;
    rl::Cli cli(program, "The six MuJoCo tasks: sizes, random-policy baselines, reward terms, termination");
    std::vector<std::string> allowed = rl::task_names();
    allowed.insert(allowed.begin(), "all");
    cli.setting("--task", cfg.task, "task, or all six")->check(rl::one_of(allowed));
    cli.setting("--episodes", cfg.episodes, "random-policy episodes per task")->check(rl::in_range(1, 100000));
    cli.flag_setting(
        "--contact-forces", cfg.contact_forces,
        "Ant: compute cfrc_ext (mj_rnePostConstraint) as v2 did on MuJoCo 1.50; --no-contact-forces leaves it 0");
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    const auto default_path = rl::default_run_path("random", cfg.task, "default", run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    rl::exit_if_dry_run(cli, run);  // every setting checked: print the config.toml, write nothing
    const auto start = std::chrono::steady_clock::now();

    const std::vector<std::string> tasks =
        cfg.task == "all" ? rl::task_names() : std::vector<std::string>{cfg.task};
    rl::CsvTable baselines({"task", "episodes", "return_mean", "return_std", "length_mean", "length_std",
                            "terminated_fraction", "forward", "healthy", "control", "contact", "distance",
                            "velocity", "zero_action_length", "zero_action_terminated"});
    rl::CsvTable episodes({"task", "episode", "return", "length", "terminated", "forward", "healthy", "control",
                           "contact", "distance", "velocity"});
    rl::Progress progress("random-policy episodes", tasks.size() * static_cast<std::uint64_t>(cfg.episodes),
                          !run.quiet);
    std::uint64_t done_episodes = 0;
    std::int64_t total_steps = 0;
    std::string table = fmt::format("{:<23} {:>4} {:>4} {:>8} {:>6}   {:>17} {:>15} {:>6}   {:>11}\n", "task", "obs",
                                    "act", "action", "dt", "random return", "length", "term.", "zero action");
    for (const std::string& name : tasks) {
      rl::TaskOptions options;
      options.contact_forces = cfg.contact_forces;
      auto task = rl::make_task(name, options);
      // Separate streams for the resets and the actions of each task.
      rl::Rng reset_rng = rl::Rng::stream(run.seed, "reset/" + name);
      rl::Rng action_rng = rl::Rng::stream(run.seed, "actions/" + name);
      std::vector<double> returns, lengths;
      rl::RewardTerms total_terms;
      int terminated = 0;
      std::vector<double> action(task->act_dim());
      for (int e = 0; e < cfg.episodes; ++e) {
        task->reset(reset_rng);
        rl::RewardTerms terms;
        double episode_return = 0;
        rl::StepResult r;
        do {
          for (std::size_t i = 0; i < action.size(); ++i)
            action[i] = action_rng.uniform(task->act_low()[i], task->act_high()[i]);
          r = task->step(std::span<const double>(action));
          episode_return += r.reward;
          terms.forward += r.terms.forward;
          terms.healthy += r.terms.healthy;
          terms.control += r.terms.control;
          terms.contact += r.terms.contact;
          terms.distance += r.terms.distance;
          terms.velocity += r.terms.velocity;
        } while (!task->done());
        total_steps += task->steps();
        returns.push_back(episode_return);
        lengths.push_back(task->steps());
        terminated += r.terminated;
        episodes.row(name, e, episode_return, task->steps(), int(r.terminated), terms.forward, terms.healthy,
                     terms.control, terms.contact, terms.distance, terms.velocity);
        total_terms.forward += terms.forward / cfg.episodes;
        total_terms.healthy += terms.healthy / cfg.episodes;
        total_terms.control += terms.control / cfg.episodes;
        total_terms.contact += terms.contact / cfg.episodes;
        total_terms.distance += terms.distance / cfg.episodes;
        total_terms.velocity += terms.velocity / cfg.episodes;
        progress.update(++done_episodes);
      }
      // Zero actions from the reference pose at rest: how long does the model stay up on its own?
      rl::TaskOptions rest = options;
      rest.reset_noise = false;
      auto still = rl::make_task(name, rest);
      still->reset(reset_rng);  // draws nothing without noise
      std::fill(action.begin(), action.end(), 0.0);
      rl::StepResult z;
      do z = still->step(std::span<const double>(action));
      while (!still->done());
      const double term_fraction = static_cast<double>(terminated) / cfg.episodes;
      const rl::stats::Summary ret = rl::stats::summarize(returns), len = rl::stats::summarize(lengths);
      baselines.row(name, cfg.episodes, ret.mean, ret.std, len.mean, len.std, term_fraction,
                    total_terms.forward, total_terms.healthy, total_terms.control, total_terms.contact,
                    total_terms.distance, total_terms.velocity, still->steps(), int(z.terminated));
      table += fmt::format(
          "{:<23} {:>4} {:>4} {:>8} {:>6.3f}   {:>8.1f} +- {:>5.1f} {:>6.1f} +- {:>5.1f} {:>5.0f}%   {:>4} {}\n", name,
          task->obs_dim(), task->act_dim(), fmt::format("[{:g},{:g}]", task->act_low()[0], task->act_high()[0]),
          task->dt(), ret.mean, ret.std, len.mean, len.std, 100 * term_fraction, still->steps(),
          z.terminated ? "terminated" : "truncated");
    }
    progress.finish();
    std::cout << table;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path);
    folder.save("baselines.csv", baselines);
    folder.save("episodes.csv", episodes);
    nlohmann::json summary;
    summary["tasks"] = tasks;
    summary["episodes_per_task"] = cfg.episodes;
    summary["environment_steps"] = total_steps;
    summary["wall_seconds"] = seconds;
    summary["steps_per_second"] = static_cast<double>(total_steps) / seconds;
    folder.save("summary.json", summary);
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
