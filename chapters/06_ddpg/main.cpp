// ch06_ddpg: DDPG (Lillicrap et al. 2015; the paper's Algorithm 4) on the six MuJoCo tasks, with
// checkpoints and resume. Writes episodes.csv, evaluations.csv (online and target actor),
// losses.csv, summary.json. See README.md in this folder.
#include <fmt/format.h>

#include "06_ddpg/settings.hpp"
#include "06_ddpg/train_loop.hpp"

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    ch06::DdpgConfig ddpg;
    ch06::LoopConfig loop;
    std::string preset = "our-ddpg";
    rl::Cli cli(program, "DDPG (deterministic policy gradient with target networks) on a MuJoCo task");
    cli.presets(preset, ch06::ddpg_presets());
    ch06::add_loop_settings(cli, loop);
    ch06::add_ddpg_settings(cli, ddpg);
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(loop.backend);  // before the first product
    const auto default_path = rl::default_run_path("ddpg", loop.task, preset, run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    ch06::check_loop_config(loop);
    rl::exit_if_dry_run(cli, run);
    const auto agent = ch06::make_ddpg(loop.task, ddpg, run.seed);
    const rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    ch06::train(loop, *agent, folder, run, "ddpg");
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
