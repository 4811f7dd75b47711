// ch06_ddpg: DDPG (Lillicrap et al. 2015; the paper's Algorithm 4) on the six MuJoCo tasks, with
// checkpoints and resume. Writes episodes.csv, evaluations.csv (online and target actor),
// losses.csv, summary.json. See README.md in this folder.
#include <fmt/format.h>

#include "06_ddpg/settings.hpp"
#include "06_ddpg/train_loop.hpp"

namespace {

// --preset sets these defaults; flags given on the command line override them.
void apply_preset(const std::string& name, ch06::DdpgConfig& ddpg, ch06::LoopConfig& loop) {
  loop.random_steps = loop.learning_starts = 10000;
  if (name == "our-ddpg") {  // sfujim/TD3's OurDDPG.py today: TD3's networks and settings, without its three changes
    ddpg.hidden = {256, 256};
    ddpg.actor_learning_rate = ddpg.critic_learning_rate = 3e-4;
    loop.batch_size = 256;
  } else if (name == "ddpg-2018") {  // "Our DDPG" of the TD3 paper: 400-300, lr 1e-3, batch 100
    ddpg.hidden = {400, 300};
    ddpg.actor_learning_rate = ddpg.critic_learning_rate = 1e-3;
    loop.batch_size = 100;
  } else if (name == "ddpg-original") {  // Lillicrap et al. 2015, Section 7 (docs/reference/algorithms.md 4.2)
    ddpg.hidden = {400, 300};
    ddpg.action_layer = 1;
    ddpg.init = "ddpg";
    ddpg.actor_learning_rate = 1e-4;
    ddpg.critic_learning_rate = 1e-3;
    ddpg.critic_weight_decay = 1e-2;
    ddpg.tau = 0.001;
    loop.batch_size = 64;
    loop.exploration = "ou";
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    ch06::DdpgConfig ddpg;
    ch06::LoopConfig loop;
    std::string preset = rl::flag_value(argc, argv, "--preset", "our-ddpg");
    apply_preset(preset, ddpg, loop);
    rl::Cli cli(program, "DDPG (deterministic policy gradient with target networks) on a MuJoCo task");
    cli.setting("--preset", preset,
                "named defaults: our-ddpg (sfujim/TD3's DDPG), ddpg-2018 (the TD3 paper's), ddpg-original (Lillicrap et al.)")
        ->check(rl::one_of({"our-ddpg", "ddpg-2018", "ddpg-original"}));
    ch06::add_loop_settings(cli, loop);
    ch06::add_ddpg_settings(cli, ddpg);
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(loop.backend);  // before the first product
    const auto default_path = rl::default_run_path("ddpg", loop.task, preset, run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    ch06::check_loop_config(loop);
    const auto agent = ch06::make_ddpg(loop.task, ddpg, run.seed);
    const rl::RunFolder folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    ch06::train(loop, *agent, folder, run, "ddpg");
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
