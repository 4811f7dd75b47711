// ch07_td3: TD3 (Fujimoto et al. 2018) on the six MuJoCo tasks, with checkpoints and resume.
// Writes episodes.csv, evaluations.csv (online and target actor), losses.csv, summary.json.
// See README.md in this folder.
#include <fmt/format.h>

#include "06_ddpg/train_loop.hpp"
#include "07_td3/settings.hpp"

namespace {

// --preset sets these defaults; flags given on the command line override them.
void apply_preset(const std::string& name, ch07::Td3Config& td3, ch06::LoopConfig& loop) {
  if (name == "td3-current") {  // sfujim/TD3 today (docs/reference/algorithms.md 2.1), 10,000 random steps
    td3.base.hidden = {256, 256};
    td3.base.actor_learning_rate = td3.base.critic_learning_rate = 3e-4;
    loop.batch_size = 256;
    loop.random_steps = loop.learning_starts = 10000;
  } else if (name == "td3-2018") {  // the TD3 paper and the C-TD3 authors' code (docs/reference/algorithms.md 2.2, 3.1)
    ch07::apply_td3_2018(td3, loop);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    ch07::Td3Config td3;
    ch06::LoopConfig loop;
    std::string preset = rl::flag_value(argc, argv, "--preset", "td3-current");
    apply_preset(preset, td3, loop);
    rl::Cli cli(program, "TD3 (clipped double Q, target smoothing, delayed updates) on a MuJoCo task");
    cli.setting("--preset", preset, "named defaults: td3-current (sfujim/TD3 today) or td3-2018 (the TD3 paper, the C-TD3 code)")
        ->check(rl::one_of({"td3-current", "td3-2018"}));
    ch06::add_loop_settings(cli, loop);
    ch07::add_td3_settings(cli, td3);
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(loop.backend);  // before the first product
    const auto default_path = rl::default_run_path("td3", loop.task, preset, run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    ch06::check_loop_config(loop);
    const auto agent = ch07::make_td3(loop.task, td3, run.seed);
    const rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    ch06::train(loop, *agent, folder, run, "td3");
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
