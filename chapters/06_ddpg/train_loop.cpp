// The off-policy training loop (see train_loop.hpp): acting, storing, learning, evaluating,
// checkpointing and resuming.
#include "06_ddpg/train_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_folder.hpp"
#include "io/progress.hpp"
#include "io/stop_signal.hpp"
#include "stats/summary.hpp"
#include "tasks/mujoco_task.hpp"

namespace ch06 {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
// Adds the seconds from its construction to its destruction to `total`: one scope's share of the run.
class AddElapsed {
 public:
  explicit AddElapsed(double& total) : total_(total), start_(Clock::now()) {}
  AddElapsed(const AddElapsed&) = delete;
  AddElapsed& operator=(const AddElapsed&) = delete;
  ~AddElapsed() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  double& total_;
  Clock::time_point start_;
};
}  // namespace

void add_loop_settings(rl::Cli& cli, LoopConfig& cfg) {
  cli.setting("--task", cfg.task, "one of the six MuJoCo tasks")->check(rl::one_of(rl::task_names()));
  cli.setting("--total-timesteps", cfg.total_timesteps, "environment steps (evaluation steps not counted, unless --eval-in-budget)")->check(rl::in_range(1, 1e9));
  cli.setting("--random-steps", cfg.random_steps, "uniform random actions for the first steps")->check(rl::at_least(0));
  cli.setting("--learning-starts", cfg.learning_starts, "environment steps before the first gradient step")
      ->check(rl::at_least(0));
  cli.setting("--buffer-size", cfg.buffer_size, "replay buffer capacity (first in, first out)")->check(rl::in_range(1, 1e8));
  cli.setting("--batch-size", cfg.batch_size, "transitions per gradient step")->check(rl::in_range(1, 65536));
  cli.setting("--exploration", cfg.exploration, "exploration noise: gaussian, N(0, exploration_noise^2); or ou, Ornstein-Uhlenbeck")->check(rl::one_of({"gaussian", "ou"}));
  cli.setting("--exploration-noise", cfg.exploration_noise, "sigma of the exploration noise ([-1, 1] units)")
      ->check(rl::in_range(0, 10));
  cli.setting("--ou-theta", cfg.ou_theta, "Ornstein-Uhlenbeck mean reversion (original DDPG)")->check(rl::in_range(0, 1));
  cli.setting("--ou-sigma", cfg.ou_sigma, "Ornstein-Uhlenbeck noise scale (original DDPG)")->check(rl::in_range(0, 10));
  cli.setting("--train-schedule", cfg.train_schedule, "step: one update per environment step; episode: as many updates as the episode had steps, at its end")
      ->check(rl::one_of({"step", "episode"}));
  cli.flag_setting("--timeout-terminal", cfg.timeout_terminal,
                   "store time-limit ends as terminal (errata 9); the default bootstraps through them");
  cli.flag_setting("--contact-forces", cfg.contact_forces, "Ant: compute cfrc_ext with mj_rnePostConstraint, as v2 on MuJoCo 1.50 did (chapter 05)");
  cli.setting("--eval-freq", cfg.eval_freq, "environment steps between evaluations")->check(rl::at_least(1));
  cli.setting("--eval-episodes", cfg.eval_episodes, "deterministic episodes per actor per evaluation (the swap test's sample)")
      ->check(rl::in_range(1, 10000));
  cli.setting("--report-episodes", cfg.report_episodes,
              "episodes per actor per evaluation for the reported curve, of which the first --eval-episodes are "
              "the swap test's (0: --eval-episodes)")
      ->check(rl::in_range(0, 10000));
  cli.flag_setting("--eval-target", cfg.eval_target, "also evaluate the target actor (Appendix C)");
  cli.flag_setting("--eval-in-budget", cfg.eval_in_budget,
                   "count evaluation steps towards --total-timesteps (errata 9); the default does not");
  cli.flag_setting("--store-eval", cfg.store_eval,
                   "store evaluation transitions in the replay buffer (errata 9); the default does not");
  cli.flag_setting("--paired-evaluation", cfg.paired_evaluation,
                   "evaluate both actors from the same start states (default: independent streams)");
  cli.setting("--eval-threads", cfg.eval_threads, "threads stepping the evaluation copies (results do not depend on it)")
      ->check(rl::in_range(1, 256));
  cli.setting("--checkpoint-freq", cfg.checkpoint_freq, "environment steps between checkpoints")->check(rl::at_least(1));
  cli.setting("--log-losses-every", cfg.log_losses_every, "gradient steps between rows of losses.csv")
      ->check(rl::at_least(1));
  cli.setting("--backend", cfg.backend, rl::nn::kBackendHelp)->check(rl::nn::backend_check());
  cli.flag_setting("--check-finite", cfg.check_finite,
                   "end the run as diverged (exit 4) at a NaN or infinity in an observation, a critic loss or an actor");
}

void check_loop_config(const LoopConfig& cfg) {
  if (cfg.report_episodes != 0 && cfg.report_episodes < cfg.eval_episodes)
    throw rl::UsageError(fmt::format("--report-episodes {} is below --eval-episodes {}; allowed: 0 or >= {}",
                                     cfg.report_episodes, cfg.eval_episodes, cfg.eval_episodes));
  if (cfg.buffer_size < cfg.batch_size)
    throw rl::UsageError(fmt::format("--buffer-size {} is smaller than --batch-size {}; allowed: >= batch size",
                                     cfg.buffer_size, cfg.batch_size));
}

namespace {

// For tests: RL_TEST_CRASH_IN_CHECKPOINT=k kills the process (SIGKILL) in the middle of writing the k-th
// checkpoint of this process (after its state file, before the folder is complete).
int crash_in_checkpoint() {
  const char* v = std::getenv("RL_TEST_CRASH_IN_CHECKPOINT");
  return v ? std::atoi(v) : 0;
}

// For tests: RL_TEST_TERM_IN_CHECKPOINT=k sends this process SIGTERM in the middle of its k-th
// checkpoint and of every one after it (so the checkpoint the stop asks for gets a second signal);
// RL_TEST_TERM_IN_FINAL_WRITE=1 sends it while the finished run writes its files.
int term_in_checkpoint() {
  const char* v = std::getenv("RL_TEST_TERM_IN_CHECKPOINT");
  return v ? std::atoi(v) : 0;
}
bool term_in_final_write() { return std::getenv("RL_TEST_TERM_IN_FINAL_WRITE") != nullptr; }

// For tests: RL_TEST_POISON_OBSERVATION_AT=N puts a NaN into entry 0 of the observation the agent
// sees after environment step N (a poisoned sensor), to make a run diverge on purpose.
std::int64_t poison_observation_at() {
  const char* v = std::getenv("RL_TEST_POISON_OBSERVATION_AT");
  return v ? std::atoll(v) : -1;
}

}  // namespace

std::int64_t replay_capacity(const LoopConfig& cfg, int max_episode_steps) {
  std::int64_t most = cfg.total_timesteps;
  if (cfg.store_eval && !cfg.eval_in_budget) {
    const std::int64_t evaluations = cfg.total_timesteps / cfg.eval_freq + 2;  // step 0 and a final one
    const std::int64_t per = (cfg.eval_target ? 2 : 1) * std::max(cfg.eval_episodes, cfg.report_episodes);
    most += evaluations * per * max_episode_steps;
  }
  return std::min(cfg.buffer_size, most);
}

namespace {

// The first entry of `x` that is not finite, or -1.
std::ptrdiff_t first_not_finite(std::span<const float> x) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) return static_cast<std::ptrdiff_t>(i);
  return -1;
}

// "" if every parameter of `net` is finite, else which tensor holds what.
std::string not_finite_parameter(rl::nn::Mlp& net, const std::string& name) {
  for (const auto& t : rl::nn::network_tensors(net, name + ".")) {
    const std::span<const float> v(static_cast<const float*>(t.data), static_cast<std::size_t>(t.rows * t.cols));
    if (const auto i = first_not_finite(v); i >= 0) return fmt::format("{} is {} at entry {}", t.name, v[static_cast<std::size_t>(i)], i);
  }
  return "";
}

}  // namespace

void train(const LoopConfig& cfg, Agent& agent, const rl::RunFolder& folder, const rl::RunOptions& run,
           const std::string& algo, const LoopHooks& hooks) {
  check_loop_config(cfg);
  rl::TaskOptions task_options;
  task_options.contact_forces = cfg.contact_forces;
  auto task = rl::make_task(cfg.task, task_options);
  const int obs_dim = task->obs_dim(), act_dim = task->act_dim();
  std::vector<double> max_action(static_cast<std::size_t>(act_dim));
  for (int i = 0; i < act_dim; ++i) {
    const double lo = task->act_low()[static_cast<std::size_t>(i)], hi = task->act_high()[static_cast<std::size_t>(i)];
    if (lo != -hi) throw std::runtime_error(cfg.task + ": the loop needs symmetric action bounds");
    max_action[static_cast<std::size_t>(i)] = hi;
  }
  if (agent.actor().in() != obs_dim || agent.actor().out() != act_dim)
    throw std::logic_error("train: the agent's networks do not fit the task");
  rl::BatchEvaluator evaluator(*task, std::max(cfg.eval_episodes, cfg.report_episodes), cfg.eval_threads);

  // Independent streams (common/random/rng.hpp): every consumer has its own.
  rl::Rng explore_rng = rl::Rng::stream(run.seed, "exploration");
  rl::Rng replay_rng = rl::Rng::stream(run.seed, "replay");
  rl::Rng env_rng = rl::Rng::stream(run.seed, "env");
  rl::Rng eval_rng = rl::Rng::stream(run.seed, "evaluation");
  rl::ReplayBuffer buffer(obs_dim, act_dim, replay_capacity(cfg, task->max_episode_steps()));
  rl::Batch batch;

  rl::CsvTable episodes({"step", "episode", "actor", "return", "length", "terminated"});
  rl::CsvTable evaluations({"step", "actor", "episode", "return", "length"});
  rl::CsvTable losses({"step", "critic_loss", "actor_loss", "q_mean", "gradient_step"});

  // The loop's own state, all of it in the checkpoint.
  std::int64_t step = 0, episode = 0, episode_length = 0, checkpoints_written = 0, resumes = 0, eval_steps = 0;
  double episode_return = 0, seconds_before = 0, last_online_mean = 0, last_target_mean = 0, best_online_mean = -1e300;
  bool collecting_with_target = false;
  ch06::TrainStats last_stats;
  double last_actor_loss = 0;
  std::vector<double> ou(static_cast<std::size_t>(act_dim), 0.0);
  rl::TaskState task_state = task->state();  // sizes for the checkpoint

  rl::CheckpointState state;
  agent.checkpoint(state);
  state.rng("exploration", explore_rng);
  state.rng("replay", replay_rng);
  state.rng("env", env_rng);
  state.rng("evaluation", eval_rng);
  state.i64("loop.step", step);
  state.i64("loop.episode", episode);
  state.i64("loop.episode_length", episode_length);
  state.i64("loop.checkpoints", checkpoints_written);
  state.i64("loop.resumes", resumes);
  state.i64("loop.eval_steps", eval_steps);
  state.f64("loop.episode_return", episode_return);
  state.f64("loop.seconds", seconds_before);
  state.f64("loop.last_online_mean", last_online_mean);
  state.f64("loop.last_target_mean", last_target_mean);
  state.f64("loop.best_online_mean", best_online_mean);
  state.f64("loop.last_actor_loss", last_actor_loss);
  state.boolean("loop.collecting_with_target", collecting_with_target);
  state.f64s("loop.ou", ou);
  std::int64_t task_steps = 0, buffer_size = 0, buffer_next = 0;
  bool task_done = true;
  state.i64("task.steps", task_steps);
  state.boolean("task.done", task_done);
  state.f64("task.time", task_state.time);
  state.f64s("task.qpos", task_state.qpos);
  state.f64s("task.qvel", task_state.qvel);
  state.f64s("task.act", task_state.act);
  state.f64s("task.ctrl", task_state.ctrl);
  state.f64s("task.qacc_warmstart", task_state.qacc_warmstart);
  state.f64("task.x_before", task_state.x_before);
  task_state.obs.assign(static_cast<std::size_t>(obs_dim), 0.0);
  state.f64s("task.obs", task_state.obs);
  state.i64("replay.size", buffer_size);
  state.i64("replay.next", buffer_next);
  if (hooks.checkpoint) hooks.checkpoint(state);

  const fs::path checkpoint_dir = folder.file("checkpoints");
  const rl::CheckpointFolder checkpoints(checkpoint_dir);  // the newest two, each with its manifest
  auto save_outputs = [&](const fs::path& dir) {
    rl::write_file_atomic(dir / "episodes.csv", episodes.str());
    rl::write_file_atomic(dir / "evaluations.csv", evaluations.str());
    rl::write_file_atomic(dir / "losses.csv", losses.str());
    if (hooks.files)
      for (const auto& [name, text] : hooks.files()) rl::write_file_atomic(dir / name, text);
  };

  const auto start = Clock::now();
  // Time inside the updates and inside the evaluations in this process, for the loop's overhead
  // (summary.json; not checkpointed: wall times are the one thing a resume does not reproduce).
  double update_seconds = 0, eval_seconds = 0;
  auto elapsed = [&] { return seconds_before + std::chrono::duration<double>(Clock::now() - start).count(); };

  auto write_checkpoint = [&] {
    ++checkpoints_written;
    // Copy into the registered vectors in place: the checkpoint holds pointers to their storage.
    const rl::TaskState ts = task->state();
    std::copy(ts.qpos.begin(), ts.qpos.end(), task_state.qpos.begin());
    std::copy(ts.qvel.begin(), ts.qvel.end(), task_state.qvel.begin());
    std::copy(ts.act.begin(), ts.act.end(), task_state.act.begin());
    std::copy(ts.ctrl.begin(), ts.ctrl.end(), task_state.ctrl.begin());
    std::copy(ts.qacc_warmstart.begin(), ts.qacc_warmstart.end(), task_state.qacc_warmstart.begin());
    std::copy(ts.obs.begin(), ts.obs.end(), task_state.obs.begin());
    task_state.time = ts.time;
    task_state.x_before = ts.x_before;
    task_steps = ts.steps;
    task_done = ts.done;
    buffer_size = buffer.size();
    buffer_next = buffer.next_index();
    const double saved_seconds = seconds_before;
    seconds_before = elapsed();
    checkpoints.write(step, [&](const fs::path& tmp) {
      state.save(tmp / "state.bin");
      static int written_here = 0;
      if (++written_here == crash_in_checkpoint()) std::raise(SIGKILL);  // a kill in the middle of a checkpoint
      if (term_in_checkpoint() > 0 && written_here >= term_in_checkpoint()) std::raise(SIGTERM);
      rl::nn::save_tensors(tmp / "replay.bin", buffer.tensors());
      save_outputs(tmp);
    });
    seconds_before = saved_seconds;
    save_outputs(folder.path());  // the results so far, for plots of a run in progress
  };

  // Resume: the latest complete checkpoint, if any (otherwise the run starts over, which gives
  // the same files).
  bool resumed = false;
  if (folder.resumed()) {
    std::int64_t saved_step = -1;
    const fs::path latest = checkpoints.latest_intact(saved_step, [](const std::string& line) { fmt::print(stderr, "{}\n", line); });
    if (!latest.empty()) {
      state.load(latest / "state.bin");
      buffer.restore_extent(buffer_size, buffer_next);
      rl::nn::load_tensors(latest / "replay.bin", buffer.tensors());
      episodes.restore(rl::read_file(latest / "episodes.csv"));
      evaluations.restore(rl::read_file(latest / "evaluations.csv"));
      losses.restore(rl::read_file(latest / "losses.csv"));
      if (hooks.restore_file)
        for (const auto& entry : fs::directory_iterator(latest)) {
          const std::string name = entry.path().filename().string();
          if (name != "state.bin" && name != "replay.bin" && name != "episodes.csv" && name != "evaluations.csv" &&
              name != "losses.csv" && name != "MANIFEST")
            hooks.restore_file(name, rl::read_file(entry.path()));
        }
      task_state.steps = static_cast<int>(task_steps);
      task_state.done = task_done;
      task->set_state(task_state);
      ++resumes;
      resumed = true;
      if (!run.quiet) fmt::print("resuming {} from its checkpoint at step {}\n", folder.path().string(), step);
    }
    checkpoints.remove_temporaries();
  }

  // Deterministic evaluation of one actor: eval_episodes episodes on the evaluator's copies.
  std::vector<float> sink_obs(static_cast<std::size_t>(obs_dim)), sink_next(static_cast<std::size_t>(obs_dim)),
      sink_action(static_cast<std::size_t>(act_dim));
  const rl::TransitionSink sink = [&](const std::vector<double>& o, std::span<const float> a, double r,
                                      const std::vector<double>& o2, bool terminated, bool truncated) {
    ++eval_steps;
    if (!cfg.store_eval) return;
    for (int i = 0; i < obs_dim; ++i) {
      sink_obs[static_cast<std::size_t>(i)] = static_cast<float>(o[static_cast<std::size_t>(i)]);
      sink_next[static_cast<std::size_t>(i)] = static_cast<float>(o2[static_cast<std::size_t>(i)]);
    }
    for (std::size_t i = 0; i < a.size(); ++i)  // the buffer holds actions in [-1, 1]
      sink_action[i] = static_cast<float>(static_cast<double>(a[i]) / max_action[i]);
    buffer.add(sink_obs, sink_action, static_cast<float>(r), sink_next, terminated || (truncated && cfg.timeout_terminal), truncated);
  };
  auto evaluate_actor_with = [&](rl::nn::Mlp& actor, rl::Rng& rng) {
    return evaluator.run(
        [&](Eigen::Map<const Eigen::MatrixXf> obs, Eigen::Map<Eigen::MatrixXf> act) {
          const rl::nn::MatrixMap a = actor.forward(obs);
          for (Eigen::Index j = 0; j < act.cols(); ++j)
            for (Eigen::Index i = 0; i < act.rows(); ++i)
              act(i, j) = static_cast<float>(static_cast<double>(a(i, j)) * max_action[static_cast<std::size_t>(i)]);
        },
        rng, (cfg.store_eval || cfg.eval_in_budget) ? &sink : nullptr);
  };
  auto evaluate_actor = [&](rl::nn::Mlp& actor) { return evaluate_actor_with(actor, eval_rng); };
  auto evaluate = [&] {
    const AddElapsed timing(eval_seconds);
    auto mean_of = [](const std::vector<rl::EpisodeResult>& r) {
      std::vector<double> returns;
      for (const auto& e : r) returns.push_back(e.ret);
      return rl::stats::summarize(returns).mean;
    };
    rl::Rng paired_rng = eval_rng;  // the start states of the online episodes, for --paired-evaluation
    const auto online = evaluate_actor(agent.actor());
    for (std::size_t i = 0; i < online.size(); ++i)
      evaluations.row(step, "online", i, online[i].ret, online[i].length);
    std::vector<rl::EpisodeResult> target;
    if (cfg.eval_target) {
      target = cfg.paired_evaluation ? evaluate_actor_with(agent.actor_target(), paired_rng) : evaluate_actor(agent.actor_target());
      for (std::size_t i = 0; i < target.size(); ++i)
        evaluations.row(step, "target", i, target[i].ret, target[i].length);
    }
    last_online_mean = mean_of(online);  // the reported means: every episode
    last_target_mean = mean_of(target);
    best_online_mean = std::max(best_online_mean, last_online_mean);
    if (!hooks.after_evaluation) return;
    if (online.size() == static_cast<std::size_t>(cfg.eval_episodes)) return hooks.after_evaluation(step, online, target);
    auto first = [&](const std::vector<rl::EpisodeResult>& r) {  // the test's sample: the first eval_episodes
      return std::vector<rl::EpisodeResult>(r.begin(), r.begin() + std::min<std::ptrdiff_t>(cfg.eval_episodes, std::ssize(r)));
    };
    hooks.after_evaluation(step, first(online), first(target));
  };

  auto start_episode = [&] {
    task->reset(env_rng);
    std::fill(ou.begin(), ou.end(), 0.0);
    if (!hooks.collect_every_step) collecting_with_target = hooks.collect_with_target ? hooks.collect_with_target(episode) : false;
  };

  if (!resumed) {
    evaluate();  // step 0: the untrained actor, as the TD3 curves start
    start_episode();
  }

  rl::nn::Matrix obs_column(obs_dim, 1);
  std::vector<float> action(static_cast<std::size_t>(act_dim)), obs_f(static_cast<std::size_t>(obs_dim)),
      next_obs_f(static_cast<std::size_t>(obs_dim));
  std::vector<double> env_action(static_cast<std::size_t>(act_dim));
  std::string diverged;  // why the run diverged, or empty
  const std::int64_t poison_at = poison_observation_at();
  // Both actors' parameters, checked before each evaluation (a NaN there would be evaluated otherwise).
  auto check_actors = [&]() -> std::string {
    for (auto [net, name] : {std::pair<rl::nn::Mlp*, const char*>{&agent.actor(), "actor"}, {&agent.actor_target(), "actor_target"}})
      if (std::string what = not_finite_parameter(*net, name); !what.empty())
        return fmt::format("the parameter {} at environment step {}", what, step);
    return "";
  };
  auto learn = [&](std::int64_t iterations) {
    const AddElapsed timing(update_seconds);
    for (std::int64_t k = 0; k < iterations && diverged.empty(); ++k) {
      buffer.sample(cfg.batch_size, replay_rng, batch);
      last_stats = agent.train(batch);
      if (cfg.check_finite && !std::isfinite(last_stats.critic_loss))
        diverged = fmt::format("the critic loss is {} at gradient step {} (environment step {})", last_stats.critic_loss,
                               agent.iterations(), step);
      if (last_stats.actor_updated) last_actor_loss = last_stats.actor_loss;
      if (agent.iterations() % cfg.log_losses_every == 0)
        losses.row(step, last_stats.critic_loss, last_actor_loss, last_stats.q_mean, agent.iterations());
    }
  };

  rl::Progress progress(algo + " " + cfg.task, static_cast<std::uint64_t>(cfg.total_timesteps), !run.quiet);
  const rl::StopSignals stop;  // SIGTERM, SIGINT: checkpoint and exit 5
  // The budget: environment steps of training, plus evaluation steps with --eval-in-budget.
  auto budget_used = [&] { return step + (cfg.eval_in_budget ? eval_steps : 0); };
  while (budget_used() < cfg.total_timesteps) {
    // (act)
    const std::vector<double>& o = task->observation();
    for (int i = 0; i < obs_dim; ++i) obs_f[static_cast<std::size_t>(i)] = static_cast<float>(o[static_cast<std::size_t>(i)]);
    if (step < cfg.random_steps) {
      for (auto& a : action) a = static_cast<float>(explore_rng.uniform(-1.0, 1.0));
    } else {
      if (hooks.collect_every_step && hooks.collect_with_target) collecting_with_target = hooks.collect_with_target(step);
      for (int i = 0; i < obs_dim; ++i) obs_column(i, 0) = obs_f[static_cast<std::size_t>(i)];
      rl::nn::Mlp& behaviour = collecting_with_target ? agent.actor_target() : agent.actor();
      const rl::nn::MatrixMap pi = behaviour.forward(obs_column);
      for (int i = 0; i < act_dim; ++i) {
        auto& n = ou[static_cast<std::size_t>(i)];
        if (cfg.exploration == "ou") n += -cfg.ou_theta * n + cfg.ou_sigma * explore_rng.normal();
        else n = cfg.exploration_noise * explore_rng.normal();
        action[static_cast<std::size_t>(i)] = std::clamp(pi(i, 0) + static_cast<float>(n), -1.0f, 1.0f);
      }
    }
    // (step)
    for (int i = 0; i < act_dim; ++i)
      env_action[static_cast<std::size_t>(i)] = static_cast<double>(action[static_cast<std::size_t>(i)]) * max_action[static_cast<std::size_t>(i)];
    const rl::StepResult r = task->step(std::span<const double>(env_action));
    ++step;
    ++episode_length;
    episode_return += r.reward;
    const std::vector<double>& o2 = task->observation();
    for (int i = 0; i < obs_dim; ++i) next_obs_f[static_cast<std::size_t>(i)] = static_cast<float>(o2[static_cast<std::size_t>(i)]);
    if (step == poison_at) next_obs_f[0] = std::numeric_limits<float>::quiet_NaN();
    if (cfg.check_finite && diverged.empty())
      if (const auto i = first_not_finite(next_obs_f); i >= 0)
        diverged = fmt::format("the observation of {} has {} at entry {} after environment step {}", cfg.task,
                               next_obs_f[static_cast<std::size_t>(i)], i, step);
    // (store): a time-limit end is not terminal, unless --timeout-terminal says so.
    const bool terminal = r.terminated || (r.truncated && cfg.timeout_terminal);
    buffer.add(obs_f, action, static_cast<float>(r.reward), next_obs_f, terminal, r.truncated);
    // (learn)
    if (cfg.train_schedule == "step" && step > cfg.learning_starts) learn(1);
    if (r.terminated || r.truncated) {
      const char* actor = step <= cfg.random_steps ? "random"
                          : hooks.collect_every_step ? "mixed"
                          : (collecting_with_target ? "target" : "online");
      episodes.row(step, episode, actor, episode_return, episode_length, int(r.terminated));
      if (cfg.train_schedule == "episode" && step > cfg.learning_starts) learn(episode_length);
      ++episode;
      episode_return = 0;
      episode_length = 0;
      start_episode();
    }
    // (evaluate)
    if (step % cfg.eval_freq == 0 && cfg.check_finite && diverged.empty()) diverged = check_actors();
    if (step % cfg.eval_freq == 0 && diverged.empty()) evaluate();  // a diverged actor is not evaluated
    progress.update(static_cast<std::uint64_t>(step), last_online_mean);
    if (!diverged.empty()) break;  // the checkpoints before it are kept; none is written after it
    // (checkpoint)
    if (step % cfg.checkpoint_freq == 0 && budget_used() < cfg.total_timesteps) write_checkpoint();
    if (stop.requested() && budget_used() < cfg.total_timesteps) {
      write_checkpoint();
      progress.finish();
      throw rl::Stopped(fmt::format("{} at step {}; checkpoint written; continue with --out {} --resume", stop.name(), step,
                                    folder.path().string()));
    }
  }
  if (step % cfg.eval_freq != 0 && diverged.empty()) evaluate();  // the final actors, if the last step was not an evaluation
  progress.finish();

  if (term_in_final_write()) std::raise(SIGTERM);  // the run is done: a stop now changes nothing
  save_outputs(folder.path());
  nlohmann::json summary;
  summary["algorithm"] = algo;
  summary["task"] = cfg.task;
  summary["environment_steps"] = step;
  summary["gradient_steps"] = agent.iterations();
  summary["evaluation_steps"] = eval_steps;
  summary["episodes"] = episode;
  summary["final_eval_online"] = last_online_mean;
  summary["final_eval_target"] = last_target_mean;
  summary["best_eval_online"] = best_online_mean;
  summary["wall_seconds"] = elapsed();
  summary["steps_per_second"] = static_cast<double>(step) / elapsed();
  summary["resumed"] = resumes;
  // This process only (a resumed run counts from its resume): the share of wall time in updates.
  summary["update_seconds"] = update_seconds;
  summary["evaluation_seconds"] = eval_seconds;
  if (!diverged.empty()) summary["diverged"] = diverged;  // a result, not a fault: the run is complete
  if (hooks.summary) hooks.summary(summary);
  if (diverged.empty()) {  // the final policies, to watch or evaluate again (nn/serialize.hpp's format)
    rl::nn::save_tensors(folder.file("actor.bin"), rl::nn::network_tensors(agent.actor(), "actor."));
    rl::nn::save_tensors(folder.file("actor_target.bin"), rl::nn::network_tensors(agent.actor_target(), "actor_target."));
  }
  folder.save("summary.json", summary);  // last: it marks the run complete
  if (diverged.empty()) fs::remove_all(checkpoint_dir);  // a finished run needs no checkpoint; a diverged one keeps its last good ones
  if (!diverged.empty()) throw rl::Diverged(diverged);
}

}  // namespace ch06
