// ch01_value_iteration: Value Iteration (Algorithm 1) on a tabular MDP, with the error against v*
// and both forms of the rate bound recorded at every iteration. Writes vi.csv, values.csv and
// summary.json to the run folder. See README.md in this folder.
#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "01_value_iteration/value_iteration.hpp"
#include "io/run_folder.hpp"
#include "random/rng.hpp"
#include "tabular/task_options.hpp"

namespace {

// The program's settings. Each one's doc is its --help text, where main() registers it.
struct Config {
  rl::TabularTaskOptions task;  // --task, --slippery, --mdp-file
  double gamma = 0.99;
  double epsilon = 1e-8;
  int max_iterations = 100000;
  std::string init = "zero";
};

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);  // ch01_value_iteration or ..._mine
  return rl::run_main(program, [&] {
    Config cfg;
    rl::Cli cli(program, "Value Iteration (the paper's Algorithm 1) on a tabular MDP");
    cfg.task.add_to(cli);
    cli.setting("--gamma", cfg.gamma, "discount factor")->check(rl::in_range(0, 1, rl::kOpen));
    cli.setting("--epsilon", cfg.epsilon,
                "Algorithm 1's stopping criterion: stop when ||v_k - v_{k-1}||_inf <= epsilon")
        ->check(rl::in_range(1e-14, 1e6));
    cli.setting("--max-iterations", cfg.max_iterations, "at most this many backups")->check(rl::at_least(1));
    cli.setting("--init", cfg.init,
                "initial values v_0: zero, or random (uniform between r_min/(1-gamma) and r_max/(1-gamma))")
        ->check(rl::one_of({"zero", "random"}));
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);

    // Everything is computed before the run folder is created: a malformed --mdp-file, or an
    // exercise stub in the _mine build, stops the program before anything is written.
    const rl::Mdp mdp = cfg.task.make();
    const auto default_path = rl::default_run_path("value_iteration", cfg.task.label(), "default", run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;  // --resume of a finished run
    rl::exit_if_dry_run(cli, run);  // every setting checked: print the config.toml, write nothing
    const auto start_time = std::chrono::steady_clock::now();

    // v*: Value Iteration run to (nearly) machine precision. By eq. (1.4) its own error is at most
    // gamma/(1-gamma) * tiny, which grows like 1/(1-gamma)^2: 4e-12 at gamma = 0.99 for rewards
    // in [0, 1]; summary.json records it as v_star_accuracy.
    const double r_min = mdp.reward_min(), r_max = mdp.reward_max();
    const double scale = std::max({1.0, std::abs(r_min), std::abs(r_max)}) / (1 - cfg.gamma);
    const double tiny = 4e-16 * scale;
    const auto exact = ch01::value_iteration(mdp, cfg.gamma, tiny, ch01::Vector::Zero(mdp.n_states), 10000000);
    if (!exact.converged)
      throw std::runtime_error("the reference v* did not converge in 10^7 backups; use a smaller --gamma");
    const ch01::Vector& v_star = exact.v;

    ch01::Vector v0 = ch01::Vector::Zero(mdp.n_states);
    if (cfg.init == "random") {
      rl::Rng rng = rl::Rng::stream(run.seed, "init");
      for (int s = 0; s < mdp.n_states; ++s) v0(s) = rng.uniform(r_min, r_max) / (1 - cfg.gamma);
    }
    const double initial_error = (v0 - v_star).lpNorm<Eigen::Infinity>();
    // The paper's form needs v_0 = 0 and rewards in [0, r_max] (errata 12).
    const bool paper_conditions = cfg.init == "zero" && r_min >= 0;

    rl::CsvTable table({"iteration", "delta", "error", "bound", "paper_bound"});
    bool bound_holds = true, paper_bound_holds = true;
    ch01::Vector previous = v0;
    const auto result = ch01::value_iteration(mdp, cfg.gamma, cfg.epsilon, v0, cfg.max_iterations,
                                              [&](int k, const ch01::Vector& v) {
      const double error = (v - v_star).lpNorm<Eigen::Infinity>();
      const double gk = std::pow(cfg.gamma, k);
      const double bound = gk * initial_error;                    // eq. (1.5)
      const double paper_bound = gk * r_max / (1 - cfg.gamma);  // the paper's form, Section 2.1
      const double slack = 1e-12 * scale;                         // rounding in v and v*
      bound_holds = bound_holds && error <= bound + slack;
      paper_bound_holds = paper_bound_holds && error <= paper_bound + slack;
      const std::string delta = k == 0 ? "" : fmt::format("{}", (v - previous).lpNorm<Eigen::Infinity>());
      table.row(k, delta, error, bound, paper_bound);
      previous = v;
    });

    rl::CsvTable values({"state", "value", "action", "v_star"});
    for (int s = 0; s < mdp.n_states; ++s)
      values.row(s, result.v(s), result.policy[s], v_star(s));

    const double final_error = (result.v - v_star).lpNorm<Eigen::Infinity>();
    const double guarantee = ch01::stopping_guarantee(cfg.gamma, cfg.epsilon);
    const double final_delta = result.deltas.empty() ? 0.0 : result.deltas.back();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    const auto folder = rl::RunFolder::open(cli, run, default_path);
    folder.save("vi.csv", table);
    folder.save("values.csv", values);
    folder.save("summary.json", nlohmann::json{
                                    {"task", mdp.name},
                                    {"iterations", result.iterations},
                                    {"converged", result.converged},
                                    {"final_delta", final_delta},
                                    {"final_error", final_error},
                                    {"stopping_guarantee", guarantee},
                                    {"guarantee_holds", !result.converged || final_error <= guarantee},
                                    {"bound_holds", bound_holds},
                                    {"paper_bound_holds", paper_bound_holds},
                                    {"paper_bound_conditions_met", paper_conditions},
                                    {"v_s0", result.v(0)},  // state 0: FrozenLake's start
                                    {"v_star_accuracy", ch01::stopping_guarantee(cfg.gamma, tiny)},
                                    {"wall_time_s", wall},
                                });

    fmt::print("Value Iteration on {} (gamma {}, epsilon {})\n", mdp.name, cfg.gamma, cfg.epsilon);
    if (result.converged)
      fmt::print("converged after {} iterations: ||v_k - v_(k-1)|| = {:.3g} <= epsilon\n", result.iterations,
                 final_delta);
    else
      fmt::print("NOT converged after {} iterations: ||v_k - v_(k-1)|| = {:.3g} > epsilon\n", result.iterations,
                 final_delta);
    if (result.converged)
      fmt::print("||v_k - v*|| = {:.3g}; the stopping rule guarantees <= gamma epsilon / (1 - gamma) = {:.3g}\n",
                 final_error, guarantee);
    else
      fmt::print("||v_k - v*|| = {:.3g} (the stopping rule's guarantee applies only once it stops)\n", final_error);
    fmt::print("rate bound ||v_k - v*|| <= gamma^k ||v_0 - v*||, eq. (1.5): {}\n",
               bound_holds ? "holds at every iteration" : "VIOLATED");
    fmt::print("paper's form gamma^k r_max / (1 - gamma): {} (its conditions, v_0 = 0 and rewards >= 0: {})\n",
               paper_bound_holds ? "holds at every iteration" : "violated", paper_conditions ? "met" : "not met");
    fmt::print("values v_k:\n{}", rl::render_values(mdp, result.v));
    if (const std::string picture = rl::render_policy(mdp, result.policy); !picture.empty())
      fmt::print("greedy policy (< left, v down, > right, ^ up):\n{}", picture);
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
