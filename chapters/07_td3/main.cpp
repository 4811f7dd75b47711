// ch07_td3: TD3 (Fujimoto et al. 2018) on the six MuJoCo tasks, with checkpoints and resume.
// Writes episodes.csv, evaluations.csv (online and target actor), losses.csv, summary.json.
// See README.md in this folder.
#include <fmt/format.h>

#include "06_ddpg/train_loop.hpp"
#include "07_td3/settings.hpp"

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    ch07::Td3Config td3;
    ch06::LoopConfig loop;
    std::string preset = "td3-current";
    rl::Cli cli(program, "TD3 (clipped double Q, target smoothing, delayed updates) on a MuJoCo task");
    cli.presets(preset, ch07::td3_presets());
    ch06::add_loop_settings(cli, loop);
    ch07::add_td3_settings(cli, td3);
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(loop.backend);  // before the first product
    const auto default_path = rl::default_run_path("td3", loop.task, preset, run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    ch06::check_loop_config(loop);
    rl::exit_if_dry_run(cli, run);
    const auto agent = ch07::make_td3(loop.task, td3, run.seed);
    const rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    ch06::train(loop, *agent, folder, run, "td3");
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
