// ch04_dqn: DQN (Algorithm 2) on CartPole-v1, with a target network, optional Double DQN and
// optional proportional prioritized replay. Writes episodes.csv, evaluations.csv, losses.csv and
// summary.json. See README.md in this folder.
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "04_dqn/dqn.hpp"
#include "io/progress.hpp"
#include "io/run_folder.hpp"
#include "nn/backend.hpp"
#include "rl/sum_tree.hpp"
#include "tasks/cartpole.hpp"

namespace {

using ch04::Matrix;

// The program's settings. Each one's doc is its --help text, where main() registers it.
struct Config {
  std::string task = "CartPole";
  std::string backend = rl::nn::kDefaultBackend;
  std::int64_t total_timesteps = 100000;
  std::int64_t buffer_size = 50000;
  int batch_size = 64;
  std::int64_t learning_starts = 1000;
  int train_frequency = 2;
  double start_e = 1.0;
  double end_e = 0.02;
  double exploration_fraction = 0.1;
  ch04::DqnConfig dqn;  // --learning-rate, --gamma, --target-network-frequency, --double-dqn, --loss
  bool timeout_terminal = false;
  bool prioritized = false;
  double alpha = 0.6;
  double beta = 0.4;
  double priority_epsilon = 1e-6;
  std::int64_t eval_freq = 2500;
  int eval_episodes = 100;
  int log_losses_every = 1000;
};

constexpr double kSolved = 475.0;  // CartPole-v1's reward threshold

}  // namespace

int main(int argc, char** argv) {
  const std::string program = rl::program_name(argv[0]);
  return rl::run_main(program, [&] {
    Config cfg;
    // Defaults chosen so that CartPole-v1 is solved within 100,000 steps (README.md, Results; the
    // README lists every difference from CleanRL's dqn.py). target_network_frequency counts
    // gradient steps, as the Nature DQN paper counts parameter updates.
    cfg.dqn.learning_rate = 1e-3;
    cfg.dqn.target_network_frequency = 250;
    rl::Cli cli(program, "DQN (the paper's Algorithm 2) on CartPole-v1, with optional prioritized replay");
    cli.setting("--task", cfg.task, "task (the only one of this chapter)")->check(rl::one_of({"CartPole"}));
    cli.setting("--total-timesteps", cfg.total_timesteps, "environment steps")->check(rl::in_range(1, 1e9));
    cli.setting("--buffer-size", cfg.buffer_size, "replay buffer capacity")->check(rl::in_range(1, 1e8));
    cli.setting("--batch-size", cfg.batch_size, "transitions per gradient step")->check(rl::in_range(1, 65536));
    cli.setting("--learning-starts", cfg.learning_starts, "environment steps before the first gradient step")
        ->check(rl::at_least(0));
    cli.setting("--train-frequency", cfg.train_frequency, "environment steps between gradient steps")
        ->check(rl::at_least(1));
    cli.setting("--start-e", cfg.start_e, "epsilon at the start")->check(rl::in_range(0, 1));
    cli.setting("--end-e", cfg.end_e, "epsilon at the end of the schedule")->check(rl::in_range(0, 1));
    cli.setting("--exploration-fraction", cfg.exploration_fraction,
                "fraction of --total-timesteps over which epsilon decays linearly")
        ->check(rl::in_range(0, 1));
    cli.setting("--learning-rate", cfg.dqn.learning_rate, "Adam's learning rate")
        ->check(rl::in_range(0, 1, rl::kOpenLow));
    cli.setting("--gamma", cfg.dqn.gamma, "discount factor")->check(rl::in_range(0, 1, rl::kOpenHigh));
    cli.setting("--target-network-frequency", cfg.dqn.target_network_frequency,
                "gradient steps between hard copies Q_target <- Q")->check(rl::at_least(1));
    cli.flag_setting("--double-dqn", cfg.dqn.double_dqn, "Double DQN targets");
    cli.setting("--loss", cfg.dqn.loss, "TD loss: huber (delta 1) or mse")->check(rl::one_of({"huber", "mse"}));
    cli.flag_setting("--timeout-terminal", cfg.timeout_terminal,
                     "store time-limit ends as terminal (errata 9); the default bootstraps through them");
    cli.flag_setting("--prioritized", cfg.prioritized, "proportional prioritized replay");
    cli.setting("--alpha", cfg.alpha, "prioritized replay: priority exponent")->check(rl::in_range(0, 1));
    cli.setting("--beta", cfg.beta, "prioritized replay: initial importance-sampling exponent (annealed to 1)")
        ->check(rl::in_range(0, 1));
    cli.setting("--priority-epsilon", cfg.priority_epsilon,
                "prioritized replay: added to |TD error| so no priority is 0")
        ->check(rl::positive());
    cli.setting("--eval-freq", cfg.eval_freq, "environment steps between evaluations")->check(rl::at_least(1));
    cli.setting("--eval-episodes", cfg.eval_episodes, "greedy episodes per evaluation")->check(rl::in_range(1, 10000));
    cli.setting("--log-losses-every", cfg.log_losses_every, "gradient steps between rows of losses.csv")
        ->check(rl::at_least(1));
    cli.setting("--backend", cfg.backend, rl::nn::kBackendHelp)->check(rl::nn::backend_check());
    rl::RunOptions& run = cli.run_options();
    cli.parse(argc, argv);
    rl::nn::set_backend(cfg.backend);
    const auto default_path =
        rl::default_run_path("dqn", cfg.task, cfg.prioritized ? "prioritized" : "default", run.seed);
    if (rl::RunFolder::finished_already(run, default_path)) return 0;
    rl::exit_if_dry_run(cli, run);  // every setting checked: print the config.toml, write nothing
    const auto start_time = std::chrono::steady_clock::now();

    // Independent streams: network initialisation, exploration, replay sampling, environment
    // resets for training and for evaluation.
    rl::Rng init_rng = rl::Rng::stream(run.seed, "init"), explore_rng = rl::Rng::stream(run.seed, "exploration");
    rl::Rng replay_rng = rl::Rng::stream(run.seed, "replay"), env_rng = rl::Rng::stream(run.seed, "env");
    rl::Rng eval_rng = rl::Rng::stream(run.seed, "evaluation");
    ch04::Dqn agent(rl::CartPole::kObsDim, rl::CartPole::kActions, cfg.dqn, init_rng);
    rl::ReplayBuffer buffer(rl::CartPole::kObsDim, 1, cfg.buffer_size);
    rl::SumTree tree(cfg.prioritized ? cfg.buffer_size : 1);
    rl::Batch batch;
    Matrix td_errors, weights(1, cfg.batch_size), obs_column(rl::CartPole::kObsDim, 1);
    std::vector<int> greedy_actions;

    rl::CsvTable episodes({"step", "episode", "actor", "return", "length", "terminated"});
    rl::CsvTable evaluations({"step", "actor", "episode", "return", "length"});
    rl::CsvTable losses({"step", "critic_loss", "q_mean", "gradient_step", "epsilon", "beta"});
    std::int64_t solved_at = -1;
    double best_eval = 0;

    auto greedy_action = [&](const rl::CartPole::Observation& o) {
      for (int i = 0; i < rl::CartPole::kObsDim; ++i) obs_column(i, 0) = o[i];
      agent.greedy(obs_column, greedy_actions);
      return greedy_actions[0];
    };
    // Deterministic evaluation: greedy episodes on their own environment and stream; not stored,
    // not counted as training steps.
    auto evaluate = [&](std::int64_t step) {
      double total = 0;
      rl::CartPole env;
      for (int e = 0; e < cfg.eval_episodes; ++e) {
        auto o = env.reset(eval_rng);
        double ret = 0;
        for (;;) {
          const auto s = env.step(greedy_action(o));
          ret += s.reward;
          o = s.obs;
          if (s.terminated || s.truncated) break;
        }
        evaluations.row(step, "online", e, ret, env.steps());
        total += ret;
      }
      const double mean = total / cfg.eval_episodes;
      best_eval = std::max(best_eval, mean);
      if (solved_at < 0 && mean >= kSolved) solved_at = step;
      return mean;
    };

    rl::CartPole env;
    auto obs = env.reset(env_rng);
    double episode_return = 0;
    std::int64_t episode = 0;
    double last_eval = 0;
    rl::Progress progress("dqn", static_cast<std::uint64_t>(cfg.total_timesteps), !run.quiet);
    const auto decay_steps =
        static_cast<std::int64_t>(cfg.exploration_fraction * static_cast<double>(cfg.total_timesteps));
    for (std::int64_t step = 1; step <= cfg.total_timesteps; ++step) {
      // Collect data (Algorithm 2, line 5): epsilon-greedy.
      const double epsilon = ch04::linear_schedule(cfg.start_e, cfg.end_e, decay_steps, step - 1);
      const int action =
          explore_rng.uniform() < epsilon ? static_cast<int>(explore_rng.uniform_int(2)) : greedy_action(obs);
      const auto s = env.step(action);
      episode_return += s.reward;
      const float action_value = static_cast<float>(action);
      if (cfg.prioritized) tree.update(buffer.next_index(), tree.max_priority());  // a new transition: the max priority
      const bool terminal = s.terminated || (cfg.timeout_terminal && s.truncated);
      buffer.add(obs.data(), &action_value, static_cast<float>(s.reward), s.obs.data(), terminal, s.truncated);
      obs = s.obs;
      if (s.terminated || s.truncated) {
        episodes.row(step, episode++, "online", episode_return, env.steps(), s.terminated ? 1 : 0);
        episode_return = 0;
        obs = env.reset(env_rng);
      }

      // Training phase (lines 7-10).
      if (step > cfg.learning_starts && step % cfg.train_frequency == 0) {
        const double beta = ch04::linear_schedule(cfg.beta, 1.0, cfg.total_timesteps, step);
        const Matrix* w = nullptr;
        if (cfg.prioritized) {
          // Stratified proportional sampling: one draw from each of B equal slices of the total.
          std::vector<std::int64_t> indices(cfg.batch_size);
          const double slice = tree.total() / cfg.batch_size;
          double max_w = 0;
          for (int j = 0; j < cfg.batch_size; ++j) {
            const std::int64_t i = tree.find((j + replay_rng.uniform()) * slice);
            indices[j] = i;
            const double p = tree.priority(i) / tree.total();
            weights(0, j) = static_cast<float>(std::pow(static_cast<double>(buffer.size()) * p, -beta));
            max_w = std::max(max_w, static_cast<double>(weights(0, j)));
          }
          weights /= static_cast<float>(max_w);  // normalised so the largest weight is 1
          buffer.gather(indices, batch);
          w = &weights;
        } else {
          buffer.sample(cfg.batch_size, replay_rng, batch);
        }
        const float loss = agent.train(batch, w, td_errors);
        if (cfg.prioritized) {
          for (int j = 0; j < cfg.batch_size; ++j)
            tree.update(batch.indices[j],
                        std::pow(std::abs(static_cast<double>(td_errors(0, j))) + cfg.priority_epsilon, cfg.alpha));
        }
        if (agent.gradient_steps() % cfg.log_losses_every == 0)
          losses.row(step, loss, agent.last_q_mean(), agent.gradient_steps(), epsilon, cfg.prioritized ? beta : 0.0);
      }
      if (step % cfg.eval_freq == 0) last_eval = evaluate(step);
      progress.update(static_cast<std::uint64_t>(step), last_eval);
    }
    progress.finish();

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    const auto folder = rl::RunFolder::open(cli, run, default_path, 1, rl::nn::backend_json());
    folder.save("episodes.csv", episodes);
    folder.save("evaluations.csv", evaluations);
    folder.save("losses.csv", losses);
    folder.save("summary.json",
                nlohmann::json{{"solved", solved_at >= 0},
                               {"solved_at_step", solved_at >= 0 ? nlohmann::json(solved_at) : nlohmann::json(nullptr)},
                               {"best_eval_mean", best_eval},
                               {"final_eval_mean", last_eval},
                               {"episodes", episode},
                               {"gradient_steps", agent.gradient_steps()},
                               {"wall_time_s", wall},
                               {"steps_per_s", static_cast<double>(cfg.total_timesteps) / wall}});
    fmt::print("DQN{} on CartPole-v1, seed {}: {}; best evaluation mean {:.1f}, last {:.1f}; {:.1f} s\n",
               cfg.prioritized ? " with prioritized replay" : "", run.seed,
               solved_at >= 0 ? fmt::format("solved (mean >= 475 over {} greedy episodes) at step {}",
                                            cfg.eval_episodes, solved_at)
                              : "not solved",
               best_eval, last_eval, wall);
    fmt::print("wrote {}\n", folder.path().string());
    return 0;
  });
}
