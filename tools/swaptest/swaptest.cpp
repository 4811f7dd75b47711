// swaptest: run a swap criterion of Conservative TD3 on two files of returns (one number per line;
// online first, target second) and print one JSON object with the decision.
//   swaptest --criterion welch [--confidence 0.9] [--margin E] [--relative-margin] [--range LO,HI]
//            [--bootstrap-resamples N] [--seed S] ONLINE TARGET
#include <cmath>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/cli.hpp"
#include "io/number_rows.hpp"
#include "stats/criterion_settings.hpp"
#include "stats/swap_test.hpp"

namespace {

std::vector<double> read_returns(const std::string& path) {
  std::vector<double> v;
  for (const auto& row : rl::read_number_rows(path, 1, "returns", "one return per line")) v.push_back(row[0]);
  return v;
}

nlohmann::json number_or_null(std::optional<double> x) {
  if (!x || !std::isfinite(*x)) return nullptr;
  return *x;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&]() -> int {
    rl::Cli cli(program, "Run a Conservative TD3 swap criterion on two files of returns (online, target)");
    rl::stats::CriterionConfig c;
    std::vector<double> range = {0.0, 0.0};
    rl::stats::add_criterion_settings(cli, c, range);  // the same settings, and help, as chapter 09's
    std::string online_file, target_file;
    std::uint64_t seed = 1;
    cli.app().add_option("--seed", seed, "bootstrap: seed")->capture_default_str();
    cli.app().add_option("ONLINE", online_file, "file of the online actor's returns")->required();
    cli.app().add_option("TARGET", target_file, "file of the target actor's returns")->required();
    cli.parse(argc, argv);
    rl::stats::set_range(c, range);
    const auto online = read_returns(online_file), target = read_returns(target_file);
    rl::Rng rng = rl::Rng::stream(seed, "swaptest/bootstrap");
    rl::stats::Decision d;
    try {
      d = rl::stats::decide(online, target, c, rng);
    } catch (const std::invalid_argument& e) {
      throw rl::UsageError(e.what());
    }
    nlohmann::ordered_json j;
    j["criterion"] = d.criterion;
    j["n_online"] = d.online.n;
    j["n_target"] = d.target.n;
    j["mean_online"] = d.online.mean;
    j["mean_target"] = d.target.mean;
    j["std_online"] = d.online.std;
    j["std_target"] = d.target.std;
    j["statistic"] = number_or_null(d.statistic);
    j["dof"] = number_or_null(d.dof);
    j["p_value"] = number_or_null(d.p_value);
    j["confidence"] = c.confidence;
    j["swap"] = d.swap;
    std::cout << j.dump() << '\n';
    return 0;
  });
}
