// ch02_policy_iteration: Policy Iteration (Algorithm 3) with exact or iterative evaluation, checked
// against Value Iteration; iterations to convergence of both as gamma grows; Approximate Policy
// Iteration with injected evaluation error against its bound. Writes pi.csv, values.csv,
// gamma_sweep.csv, api.csv, api_summary.csv and summary.json. See README.md in this folder.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "02_policy_iteration/policy_iteration.hpp"
#include "io/progress.hpp"
#include "io/run_folder.hpp"
#include "tabular/task_options.hpp"

namespace {

// The program's settings. Each one's doc is its --help text, where main() registers it.
struct Config {
  rl::TabularTaskOptions task;  // --task, --slippery, --mdp-file
  double gamma = 0.99;
  std::string evaluation = "exact";
  double tolerance = 1e-10;
  int max_iterations = 1000;
  double epsilon = 1e-8;
  std::vector<double> sweep_gammas = {0.5, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995, 0.999};
  std::vector<double> api_epsilons = {0.001, 0.003, 0.01, 0.03};
  int api_iterations = 100;
  std::string api_noise = "signs";
};

double sup_norm(const ch02::Vector& v) { return v.lpNorm<Eigen::Infinity>(); }

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);  // ch02_policy_iteration or ..._mine
  return rl::run_main(program, [&] {
    Config cfg;
    rl::Cli cli(program, "Policy Iteration (the paper's Algorithm 3) and Approximate Policy Iteration");
    cfg.task.add_to(cli);
    cli.setting("--gamma", cfg.gamma, "discount factor")->check(rl::in_range(0, 1, rl::kOpen));
    cli.setting("--evaluation", cfg.evaluation, "policy evaluation: exact (a linear solve) or iterative (sweeps)")
        ->check(rl::one_of({"exact", "iterative"}));
    cli.setting("--tolerance", cfg.tolerance, "iterative evaluation: stop when a sweep changes no value by more")
        ->check(rl::in_range(1e-14, 1));
    cli.setting("--max-iterations", cfg.max_iterations, "at most this many policy evaluations")->check(rl::at_least(1));
    cli.setting("--epsilon", cfg.epsilon, "Value Iteration's stopping criterion (for the comparison)")
        ->check(rl::in_range(1e-14, 1));
    cli.setting("--sweep-gammas", cfg.sweep_gammas, "discount factors of the iterations-vs-gamma sweep")
        ->check(rl::in_range(0, 1, rl::kOpen));
    cli.setting("--api-epsilons", cfg.api_epsilons, "Approximate Policy Iteration: evaluation error sizes")
        ->check(rl::at_least(0));
    cli.setting("--api-iterations", cfg.api_iterations, "Approximate Policy Iteration: iterations per epsilon")
        ->check(rl::at_least(1));
    cli.setting("--api-noise", cfg.api_noise,
                "Approximate Policy Iteration's error: uniform in [-eps, eps], or signs (+-eps with random signs)")
        ->check(rl::one_of({"uniform", "signs"}));
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);

    // Everything is computed before the run folder is created: a malformed --mdp-file, or an
    // exercise stub in the _mine build, stops the program before anything is written.
    const rl::Mdp mdp = cfg.task.make();
    const auto default_path = rl::default_run_path("policy_iteration", cfg.task.label(), "default", run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;  // --resume of a finished run
    rl::exit_if_dry_run(cli, run);  // every setting checked: print the config.toml, write nothing
    const auto start_time = std::chrono::steady_clock::now();
    const ch02::Policy pi0(mdp.n_states, 0);
    const auto evaluation = cfg.evaluation == "exact" ? ch02::Evaluation::kExact : ch02::Evaluation::kIterative;

    // 1. Policy Iteration with the chosen settings, and v* from a reference run (exact evaluation,
    // no iteration limit that matters: a finite MDP has finitely many policies).
    const auto pi = ch02::policy_iteration(mdp, cfg.gamma, evaluation, cfg.tolerance, cfg.max_iterations, pi0);
    const auto reference =
        ch02::policy_iteration(mdp, cfg.gamma, ch02::Evaluation::kExact, cfg.tolerance, 1000000, pi0);
    if (!reference.converged) throw std::runtime_error("the reference Policy Iteration did not converge");
    const ch02::Vector v_star = reference.v;
    rl::CsvTable pi_table({"iteration", "policy_changes", "sweeps", "error"});
    for (const auto& step : pi.history)
      pi_table.row(step.k, step.policy_changes, step.sweeps, sup_norm(step.v - v_star));

    // 2. Value Iteration on the same MDP: the same values, and a policy that is just as good.
    const auto vi = ch01::value_iteration(mdp, cfg.gamma, cfg.epsilon, ch02::Vector::Zero(mdp.n_states), 10000000);
    const ch02::Vector v_vi_policy = ch02::evaluate_policy_exact(mdp, vi.policy, cfg.gamma);
    const double value_gap = sup_norm(vi.v - pi.v);
    const double policy_gap = sup_norm(v_vi_policy - v_star);
    rl::CsvTable values({"state", "value_pi", "value_vi", "action_pi", "action_vi"});
    for (int s = 0; s < mdp.n_states; ++s) {
      const auto i = static_cast<std::size_t>(s);
      values.row(s, pi.v(s), vi.v(s), pi.policy[i], vi.policy[i]);
    }

    // 3. Iterations to convergence as gamma grows.
    rl::CsvTable sweep({"gamma", "vi_iterations", "pi_iterations", "pi_iterative_iterations", "pi_sweeps"});
    {
      rl::Progress progress("gamma sweep", cfg.sweep_gammas.size(), !run.quiet);
      for (std::size_t i = 0; i < cfg.sweep_gammas.size(); ++i) {
        const double g = cfg.sweep_gammas[i];
        const auto vi_g = ch01::value_iteration(mdp, g, cfg.epsilon, ch02::Vector::Zero(mdp.n_states), 10000000);
        const auto pi_g =
            ch02::policy_iteration(mdp, g, ch02::Evaluation::kExact, cfg.tolerance, cfg.max_iterations, pi0);
        const auto pi_it =
            ch02::policy_iteration(mdp, g, ch02::Evaluation::kIterative, cfg.tolerance, cfg.max_iterations, pi0);
        sweep.row(g, vi_g.iterations, pi_g.iterations, pi_it.iterations, pi_it.total_sweeps);
        progress.update(i + 1);
      }
    }

    // 4. Approximate Policy Iteration: evaluation error of size epsilon, against the bound.
    rl::CsvTable api({"epsilon", "iteration", "suboptimality", "bound", "paper_bound"});
    rl::CsvTable api_summary({"epsilon", "tail_max_suboptimality", "bound", "paper_bound", "inside_bound",
                              "inside_paper_bound"});
    const auto noise = cfg.api_noise == "uniform" ? ch02::ApiNoise::kUniform : ch02::ApiNoise::kSigns;
    bool all_inside = true;
    for (const double eps : cfg.api_epsilons) {
      rl::Rng rng = rl::Rng::stream(run.seed, fmt::format("api_noise/{}", eps));
      const auto steps =
          ch02::approximate_policy_iteration(mdp, cfg.gamma, eps, cfg.api_iterations, noise, v_star, rng);
      const double bound = ch02::api_bound(cfg.gamma, eps), printed = ch02::api_bound_as_printed(cfg.gamma, eps);
      double tail_max = 0;  // the bound is on the limsup: look at the second half of the run
      for (const auto& s : steps) {
        api.row(eps, s.k, s.suboptimality, bound, printed);
        if (2 * s.k >= cfg.api_iterations) tail_max = std::max(tail_max, s.suboptimality);
      }
      all_inside = all_inside && tail_max <= bound;
      api_summary.row(eps, tail_max, bound, printed, tail_max <= bound ? 1 : 0, tail_max <= printed ? 1 : 0);
    }

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    const auto folder = rl::RunFolder::open(cli, run, default_path);
    folder.save("pi.csv", pi_table);
    folder.save("values.csv", values);
    folder.save("gamma_sweep.csv", sweep);
    folder.save("api.csv", api);
    folder.save("api_summary.csv", api_summary);
    folder.save("summary.json", nlohmann::json{
                                    {"task", mdp.name},
                                    {"pi_iterations", pi.iterations},
                                    {"pi_converged", pi.converged},
                                    {"pi_total_sweeps", pi.total_sweeps},
                                    {"vi_iterations", vi.iterations},
                                    {"vi_pi_value_gap", value_gap},
                                    {"vi_policy_suboptimality", policy_gap},
                                    {"api_inside_bound", all_inside},
                                    {"v_s0", v_star(0)},  // state 0: FrozenLake's start
                                    {"wall_time_s", wall},
                                });

    fmt::print("Policy Iteration on {} (gamma {}, {} evaluation)\n", mdp.name, cfg.gamma, cfg.evaluation);
    fmt::print("{} after {} policy evaluations{}\n", pi.converged ? "stable policy" : "NOT converged", pi.iterations,
               evaluation == ch02::Evaluation::kIterative ? fmt::format(" ({} sweeps)", pi.total_sweeps) : "");
    fmt::print("Value Iteration (epsilon {}): {} iterations; max |v_VI - v_PI| = {:.3g}; its greedy policy is "
               "{:.3g} from optimal\n", cfg.epsilon, vi.iterations, value_gap, policy_gap);
    fmt::print("values v*:\n{}", rl::render_values(mdp, v_star));
    if (const std::string picture = rl::render_policy(mdp, pi.policy); !picture.empty())
      fmt::print("optimal policy (< left, v down, > right, ^ up):\n{}", picture);
    fmt::print("iterations to convergence as gamma grows (VI to epsilon / PI exact / PI iterative):\n");
    fmt::print("{}", sweep.str());
    fmt::print("Approximate Policy Iteration ({} error): worst ||v* - v^pi_k|| over the second half vs "
               "2 gamma eps / (1-gamma)^2 and the paper's eps / (1-gamma)^2:\n{}", cfg.api_noise, api_summary.str());
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
