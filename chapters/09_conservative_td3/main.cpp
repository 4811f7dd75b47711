// ch09_conservative_td3: Conservative TD3 (the paper's Algorithm 5, on TD3 or DDPG): the target
// actor changes only by a hard swap when a statistical test on fresh evaluation episodes says the
// online actor is better. Writes episodes.csv, evaluations.csv (both actors), swaps.csv (one row
// per test), losses.csv and summary.json. See README.md in this folder.
#include <memory>

#include <fmt/format.h>

#include "07_td3/settings.hpp"
#include "core/error.hpp"
#include "09_conservative_td3/conservative.hpp"

namespace {

// The paper's settings (Section 5.2, Appendix D), and the authors' ICLR code.
std::vector<rl::Preset> ctd3_presets() {
  nlohmann::json ctd3 = ch07::td3_2018_settings();  // "the same hyper-parameter scheme as ... TD3" (Appendix D)
  ctd3.update({{"eval_freq", 1000}, {"eval_episodes", 10}, {"confidence", 0.9},  // Section 5.2
               {"swap_start", 10000}});  // Appendix D: after the 10,000 random steps
  nlohmann::json iclr = ctd3;  // tesslerc/ConservativePolicyGradient 09172cb (docs/reference/algorithms.md 3.1)
  iclr.update({{"eval_freq", 5000}, {"confidence", 0.95}, {"swap_start", 100000}, {"train_schedule", "episode"},
               {"learning_starts", 0}, {"target_noise", "beta"}});
  return {{"ctd3", "the paper's: td3-2018, a test every 1,000 steps on 10 episodes, confidence 0.9", ctd3},
          {"ctd3-iclr", "the authors' ICLR code", iclr}};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    ch07::Td3Config td3;
    ch06::LoopConfig loop;
    ch09::ConservativeConfig cons;
    std::string base = "td3";
    std::string preset = "ctd3";
    rl::Cli cli(program, "Conservative TD3: hard target swaps on a statistical test (Algorithm 5)");
    cli.presets(preset, ctd3_presets());
    cli.setting("--base", base, "the base algorithm the rule wraps (errata 14)")->check(rl::one_of({"td3", "ddpg"}));
    ch06::add_loop_settings(cli, loop);
    ch07::add_td3_settings(cli, td3);
    ch09::add_conservative_settings(cli, cons);
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(loop.backend);  // before the first product
    ch09::check_conservative_config(cons, loop);
    const std::string algo = base == "td3" ? "ctd3" : "cddpg";
    const auto default_path = rl::default_run_path(algo, loop.task, preset, run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    ch06::check_loop_config(loop);
    rl::exit_if_dry_run(cli, run);
    std::unique_ptr<ch06::Agent> agent;
    if (base == "td3")
      agent = ch07::make_td3(loop.task, td3, run.seed);
    else
      agent = ch06::make_ddpg(loop.task, td3.base, run.seed);
    ch09::ConservativeRule rule(cons, *agent, run.seed);
    const rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    ch06::train(loop, *agent, folder, run, algo, rule.hooks());
    fmt::print("wrote {} ({} swaps, {} escapes)\n", folder.path().string(), rule.swaps(), rule.escapes());
    return 0;
  });
}
