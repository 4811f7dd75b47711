// tasks: the task inspector. Looks at the six MuJoCo tasks from the command line.
//   tasks list                                   the task names, one per line
//   tasks info TASK                              one JSON object: sizes, bounds, time step, masses
//   tasks rollout TASK --actions FILE [--seed N] [--no-reset-noise]
//                                                plays a file of actions; CSV to stdout
//   tasks random TASK [--episodes N] [--seed S]  uniform random actions: mean and std of return, length
//   tasks speed TASK [--seconds T]               steps per second against a raw mj_step loop
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/cli.hpp"
#include "io/number_rows.hpp"
#include "stats/summary.hpp"
#include "tasks/mujoco_task.hpp"

namespace {

using rl::UsageError;

nlohmann::ordered_json info_json(const rl::MujocoTask& task) {
  const mjModel* m = task.model();
  nlohmann::ordered_json j;
  j["name"] = task.name();
  j["obs_dim"] = task.obs_dim();
  j["act_dim"] = task.act_dim();
  j["act_low"] = task.act_low();
  j["act_high"] = task.act_high();
  j["timestep"] = task.timestep();
  j["frame_skip"] = task.frame_skip();
  j["dt"] = task.dt();
  j["max_episode_steps"] = task.max_episode_steps();
  j["total_mass"] = mj_getTotalmass(m);
  nlohmann::ordered_json masses = nlohmann::ordered_json::object();
  for (int b = 1; b < m->nbody; ++b) masses[mj_id2name(m, mjOBJ_BODY, b)] = m->body_mass[b];
  j["body_masses"] = masses;
  j["observation"] = task.observation_names();
  j["nq"] = m->nq;
  j["nv"] = m->nv;
  j["integrator"] = m->opt.integrator == mjINT_RK4 ? "RK4" : "Euler";
  j["mujoco_version"] = mj_versionString();
  return j;
}

// One row per step, one comma-separated number per action dimension, no header.
std::vector<std::vector<double>> read_actions(const std::string& path, int act_dim) {
  return rl::read_number_rows(path, act_dim, "actions", "one per action dimension");
}

void rollout(rl::MujocoTask& task, const std::vector<std::vector<double>>& actions, std::uint64_t seed) {
  rl::Rng rng = rl::Rng::stream(seed, "tasks/rollout");
  task.reset(rng);
  std::string out = "step,reward,terminated,truncated";
  for (int i = 0; i < task.obs_dim(); ++i) out += fmt::format(",obs_{}", i);
  out += '\n';
  for (std::size_t t = 0; t < actions.size(); ++t) {
    const rl::StepResult r = task.step(std::span<const double>(actions[t]));
    out += fmt::format("{},{:.17g},{},{}", t + 1, r.reward, int(r.terminated), int(r.truncated));
    for (double o : task.observation()) out += fmt::format(",{:.17g}", o);
    out += '\n';
    if (r.unstable) std::cerr << fmt::format("step {}: the simulation became unstable\n", t + 1);
    if (r.terminated || r.truncated) break;
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
}

void random_policy(rl::MujocoTask& task, int episodes, std::uint64_t seed) {
  rl::Rng reset_rng = rl::Rng::stream(seed, "tasks/random/reset");
  rl::Rng action_rng = rl::Rng::stream(seed, "tasks/random/actions");
  std::vector<double> returns, lengths, action(task.act_dim());
  int unstable = 0;
  for (int e = 0; e < episodes; ++e) {
    task.reset(reset_rng);
    double ret = 0;
    int length = 0;
    for (;;) {
      for (std::size_t i = 0; i < action.size(); ++i)
        action[i] = action_rng.uniform(task.act_low()[i], task.act_high()[i]);
      const rl::StepResult r = task.step(std::span<const double>(action));
      ret += r.reward;
      ++length;
      unstable += r.unstable;
      if (r.terminated || r.truncated) break;
    }
    returns.push_back(ret);
    lengths.push_back(length);
  }
  const rl::stats::Summary r = rl::stats::summarize(returns), l = rl::stats::summarize(lengths);
  nlohmann::ordered_json j;
  j["task"] = task.name();
  j["episodes"] = episodes;
  j["seed"] = seed;
  j["return_mean"] = r.mean;
  j["return_std"] = r.std;
  j["length_mean"] = l.mean;
  j["length_std"] = l.std;
  j["unstable_steps"] = unstable;
  std::cout << j.dump() << '\n';
}

// Steps per second of the task's step() against the raw loop (ctrl = action, frame_skip mj_step
// calls, and mj_rnePostConstraint where the task needs it), on the same random actions, in
// alternating rounds so that both see the same machine load. Episodes are reset in both loops
// the same way; the reset is outside the timed part.
void speed(rl::MujocoTask& task, double seconds) {
  using Clock = std::chrono::steady_clock;
  rl::Rng rng = rl::Rng::stream(1, "tasks/speed");
  const int n = 2000;  // steps per round
  std::vector<std::vector<double>> actions(n, std::vector<double>(task.act_dim()));
  for (auto& a : actions)
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = 0.3 * rng.uniform(task.act_low()[i], task.act_high()[i]);
  // The episode ends of the task loop, so that the raw loop resets at the same steps and
  // simulates exactly the same trajectories.
  std::vector<int> ends;
  bool record = false;
  auto run_round = [&](bool raw) {
    rl::Rng reset_rng = rl::Rng::stream(7, "tasks/speed/reset");
    task.reset(reset_rng);
    double busy = 0;
    std::size_t next_end = 0;
    int t = 0;
    while (t < n) {
      const int stop = raw && next_end < ends.size() ? ends[next_end++] : n;
      const auto start = Clock::now();
      for (; t < stop; ++t) {
        if (raw) {
          task.raw_step(actions[t]);
        } else {
          task.step(std::span<const double>(actions[t]));
          if (task.done()) {
            ++t;
            break;
          }
        }
      }
      busy += std::chrono::duration<double>(Clock::now() - start).count();
      if (!raw && task.done() && ends.size() < static_cast<std::size_t>(n) && (ends.empty() || ends.back() < t)) {
        if (record) ends.push_back(t);
      }
      if (t < n) task.reset(reset_rng);
    }
    return busy;
  };
  record = true;
  run_round(false);  // warm-up, and the episode ends
  record = false;
  double best_task = 1e30, best_raw = 1e30;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  int rounds = 0;
  while (rounds < 3 || Clock::now() < deadline) {
    best_task = std::min(best_task, run_round(false));
    best_raw = std::min(best_raw, run_round(true));
    ++rounds;
  }
  nlohmann::ordered_json j;
  j["task"] = task.name();
  j["steps_per_second"] = n / best_task;
  j["raw_steps_per_second"] = n / best_raw;
  j["overhead_percent"] = 100.0 * (best_task / best_raw - 1.0);
  j["rounds"] = rounds;
  j["frame_skip"] = task.frame_skip();
  std::cout << j.dump() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&]() -> int {
    CLI::App app("The task inspector: the paper's six MuJoCo tasks (Gym -v2 semantics)", program);
    app.require_subcommand(1);
    const std::string task_help = "Hopper, Walker2d, HalfCheetah, Ant, InvertedPendulum or InvertedDoublePendulum";
    std::string task_name, actions_file;
    std::uint64_t seed = 1;
    int episodes = 100;
    double seconds = 2.0;
    bool no_reset_noise = false, no_contact_forces = false;
    auto add_task = [&](CLI::App* sub) {
      sub->add_option("TASK", task_name, task_help)->required();
      sub->add_flag("--no-contact-forces", no_contact_forces,
                    "Ant: leave cfrc_ext at zero, as a literal v2 on MuJoCo 2.x");
    };
    app.add_subcommand("list", "the task names");
    add_task(app.add_subcommand("info", "one JSON object: sizes, bounds, time step, masses"));
    CLI::App* roll = app.add_subcommand("rollout", "play a file of actions (one row per step, comma separated)");
    add_task(roll);
    roll->add_option("--actions", actions_file, "the action file")->required();
    roll->add_option("--seed", seed, "seed of the reset noise");
    roll->add_flag("--no-reset-noise", no_reset_noise, "start exactly at the reference pose, at rest");
    CLI::App* rnd = app.add_subcommand("random", "uniform random actions: mean and std of return and length");
    add_task(rnd);
    rnd->add_option("--episodes", episodes, "episodes")->check(CLI::Range(1, 1000000));
    rnd->add_option("--seed", seed, "seed");
    CLI::App* spd = app.add_subcommand("speed", "steps per second against a raw mj_step loop");
    add_task(spd);
    spd->add_option("--seconds", seconds, "measuring time")->check(CLI::Range(0.0, 600.0));
    rl::parse_app(app, argc, argv);
    if (app.got_subcommand("list")) {
      for (const auto& name : rl::task_names()) std::cout << name << '\n';
      return 0;
    }
    rl::TaskOptions options;
    options.reset_noise = !no_reset_noise;
    options.contact_forces = !no_contact_forces;
    auto task = rl::make_task(task_name, options);
    if (app.got_subcommand("info")) std::cout << info_json(*task).dump(2) << '\n';
    if (app.got_subcommand("rollout")) rollout(*task, read_actions(actions_file, task->act_dim()), seed);
    if (app.got_subcommand("random")) random_policy(*task, episodes, seed);
    if (app.got_subcommand("speed")) speed(*task, seconds);
    return 0;
  });
}
