// ch08_random_walk: the stationary distribution of Proposition 1's bounded random walk for several
// improvement probabilities q, three ways (closed form, power iteration, simulation), and how far
// apart they are. Writes stationary.csv and summary.json. See README.md in this folder.
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "08_random_walk/random_walk.hpp"
#include "io/run_folder.hpp"

namespace {

// The program's settings. Each one's doc is its --help text, where main() registers it.
struct Config {
  int bins = 21;
  std::vector<double> improve_probs = {0.5, 0.6, 0.7, 0.8, 0.9};
  std::int64_t steps = 1000000;
  std::int64_t burn_in = 10000;
};

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    Config cfg;
    rl::Cli cli(program, "Proposition 1: the bounded random walk's stationary distribution, three ways");
    cli.setting("--bins", cfg.bins, "number of value bins (K + 1), from v_min to v_max")
        ->check(rl::in_range(2, 100000));
    cli.setting("--improve-probs", cfg.improve_probs, "probabilities q of a step up (the swap test improving)")
        ->check(rl::in_range(0, 1));
    cli.setting("--steps", cfg.steps, "simulated steps per q, after --burn-in")->check(rl::in_range(1, 1e10));
    cli.setting("--burn-in", cfg.burn_in, "simulated steps discarded before counting")->check(rl::in_range(0, 1e10));
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    const auto default_path = rl::default_run_path("random_walk", fmt::format("bins{}", cfg.bins), "default", run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    rl::exit_if_dry_run(cli, run);  // every setting checked: print the config.toml, write nothing
    const auto start = std::chrono::steady_clock::now();

    rl::CsvTable table({"q", "bin", "closed_form", "power_iteration", "simulation", "paper_as_printed"});
    nlohmann::json per_q = nlohmann::json::array();
    fmt::print("{:>5} {:>10} {:>12} {:>14} {:>14} {:>12}\n", "q", "E[bin]/K", "P(top bin)", "|cf - power|",
               "|cf - sim|", "iterations");
    for (const double q : cfg.improve_probs) {
      const std::vector<double> cf = ch08::stationary_closed_form(q, cfg.bins);
      const ch08::PowerIteration power = ch08::stationary_power_iteration(q, cfg.bins);
      rl::Rng rng = rl::Rng::stream(run.seed, fmt::format("walk/{}", q));
      const std::vector<double> sim = ch08::stationary_simulation(q, cfg.bins, cfg.steps, cfg.burn_in, rng);
      const std::vector<double> paper = ch08::paper_formula_as_printed(q, cfg.bins);
      double max_power = 0, max_sim = 0, mean = 0, paper_sum = 0;
      for (int k = 0; k < cfg.bins; ++k) {
        const auto i = static_cast<std::size_t>(k);
        table.row(q, k, cf[i], power.distribution[i], sim[i], paper[i]);
        max_power = std::max(max_power, std::abs(cf[i] - power.distribution[i]));
        max_sim = std::max(max_sim, std::abs(cf[i] - sim[i]));
        mean += k * cf[i];
        paper_sum += paper[i];
      }
      const double k_max = cfg.bins - 1;
      fmt::print("{:>5} {:>10.4f} {:>12.4f} {:>14.2e} {:>14.2e} {:>12}\n", q, mean / k_max, cf.back(), max_power,
                 max_sim, power.iterations);
      per_q.push_back({{"q", q}, {"mean_bin_fraction", mean / k_max}, {"p_top_bin", cf.back()},
                       {"max_abs_closed_vs_power", max_power}, {"max_abs_closed_vs_simulation", max_sim},
                       {"power_iterations", power.iterations}, {"paper_formula_sum", paper_sum}});
    }
    rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path);
    folder.save("stationary.csv", table);
    nlohmann::json summary;
    summary["bins"] = cfg.bins;
    summary["per_q"] = per_q;
    summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    folder.save("summary.json", summary);
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
