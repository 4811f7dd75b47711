// The off-policy training loop (train_loop.hpp). train() comes first: the pseudocode, one call per
// step. Then the steps, Loop's methods (loop.hpp), in the pseudocode's order; the settings last.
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

#include "06_ddpg/loop.hpp"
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

// The loop: train_loop.hpp's pseudocode, one call per step, each tagged with the step's name.
void train(const LoopConfig& cfg, Agent& agent, const rl::RunFolder& folder, const rl::RunOptions& run,
           const std::string& algo, const LoopHooks& hooks) {
  check_loop_config(cfg);
  Loop loop(cfg, agent, folder, run, hooks);
  if (!loop.resume()) {
    loop.evaluate();  // step 0: the untrained actor, as the TD3 curves start
    loop.start_episode();
  }
  rl::Progress progress(algo + " " + cfg.task, static_cast<std::uint64_t>(cfg.total_timesteps), !run.quiet);
  const rl::StopSignals stop;  // SIGTERM, SIGINT: checkpoint and exit 5
  while (loop.budget_left()) {
    loop.act();                                                                            // (act)
    const rl::StepResult r = loop.step();                                                  // (step)
    loop.store(r);                                                                         // (store)
    if (loop.learning_due()) loop.learn(1);                                                 // (learn)
    if (r.terminated || r.truncated) loop.end_episode(r);  // with train_schedule = episode, its updates
    if (loop.evaluation_due() && cfg.check_finite && loop.diverged().empty()) loop.check_actors();  // (evaluate)
    if (loop.evaluation_due() && loop.diverged().empty()) loop.evaluate();  // a diverged actor is not evaluated
    progress.update(static_cast<std::uint64_t>(loop.state().step), loop.state().last_online_mean);
    if (!loop.diverged().empty()) break;  // the checkpoints before it are kept; none is written after it
    if (loop.keep_due()) loop.keep_actors();                                               // (keep)
    if (loop.checkpoint_due()) loop.write_checkpoint();                                    // (checkpoint)
    if (stop.requested() && loop.budget_left()) {
      loop.write_checkpoint();
      progress.finish();
      throw rl::Stopped(fmt::format("{} at step {}; checkpoint written; continue with --out {} --resume", stop.name(),
                                    loop.state().step, folder.path().string()));
    }
  }
  if (!loop.evaluation_due() && loop.diverged().empty()) loop.evaluate();  // the final actors, if not just evaluated
  progress.finish();
  loop.finish(algo);
  if (!loop.diverged().empty()) throw rl::Diverged(loop.diverged());
}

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
    if (const auto i = first_not_finite(v); i >= 0)
      return fmt::format("{} is {} at entry {}", t.name, v[i], i);
  }
  return "";
}

std::vector<double> symmetric_bounds(const rl::MujocoTask& task) {
  std::vector<double> max_action;
  for (int i = 0; i < task.act_dim(); ++i) {
    const double lo = task.act_low()[i], hi = task.act_high()[i];
    if (lo != -hi) throw std::runtime_error(task.name() + ": the loop needs symmetric action bounds");
    max_action.push_back(hi);
  }
  return max_action;
}

std::unique_ptr<rl::MujocoTask> make_loop_task(const LoopConfig& cfg) {
  rl::TaskOptions options;
  options.contact_forces = cfg.contact_forces;
  return rl::make_task(cfg.task, options);
}

}  // namespace

Loop::Loop(const LoopConfig& cfg, Agent& agent, const rl::RunFolder& folder, const rl::RunOptions& run,
           const LoopHooks& hooks)
    : cfg_(cfg), agent_(agent), folder_(folder), run_(run), hooks_(hooks), task_(make_loop_task(cfg)),
      obs_dim_(task_->obs_dim()), act_dim_(task_->act_dim()), max_action_(symmetric_bounds(*task_)),
      evaluator_(*task_, std::max(cfg.eval_episodes, cfg.report_episodes), cfg.eval_threads), rng_(run.seed),
      buffer_(obs_dim_, act_dim_, replay_capacity(cfg, task_->max_episode_steps())),
      checkpoints_(folder.file("checkpoints")), obs_column_(obs_dim_, 1),
      obs_f_(obs_dim_), action_(act_dim_), next_obs_f_(obs_dim_), env_action_(act_dim_), sink_obs_(obs_dim_),
      sink_next_(obs_dim_), sink_action_(act_dim_), poison_at_(poison_observation_at()) {
  if (agent.actor().in() != obs_dim_ || agent.actor().out() != act_dim_)
    throw std::logic_error("train: the agent's networks do not fit the task");
  s_.ou.assign(act_dim_, 0.0);
  // Everything a checkpoint saves, each part registering its own (the order is the file's).
  agent_.checkpoint(checkpoint_);
  rng_.checkpoint(checkpoint_);
  s_.checkpoint(checkpoint_);
  task_->checkpoint(checkpoint_);
  buffer_.checkpoint(checkpoint_);
  if (hooks_.checkpoint) hooks_.checkpoint(checkpoint_);
  sink_ = [this](const std::vector<double>& o, std::span<const float> a, double r, const std::vector<double>& o2,
                 bool terminated, bool truncated) {
    ++s_.eval_steps;
    if (!cfg_.store_eval) return;
    for (int i = 0; i < obs_dim_; ++i) {
      sink_obs_[i] = static_cast<float>(o[i]);
      sink_next_[i] = static_cast<float>(o2[i]);
    }
    for (std::size_t i = 0; i < a.size(); ++i)  // the buffer holds actions in [-1, 1]
      sink_action_[i] = static_cast<float>(static_cast<double>(a[i]) / max_action_[i]);
    buffer_.add(sink_obs_, sink_action_, static_cast<float>(r), sink_next_,
                terminated || (truncated && cfg_.timeout_terminal), truncated);
  };
}

// The latest complete checkpoint, if any (otherwise the run starts over, which gives the same files).
bool Loop::resume() {
  if (!folder_.resumed()) return false;
  bool resumed = false;
  std::int64_t saved_step = -1;
  const fs::path latest =
      checkpoints_.latest_intact(saved_step, [](const std::string& line) { fmt::print(stderr, "{}\n", line); });
  if (!latest.empty()) {
    checkpoint_.load(latest / "state.bin");  // the task and the buffer's extent too
    rl::nn::load_tensors(latest / "replay.bin", buffer_.tensors());
    episodes_.restore(rl::read_file(latest / "episodes.csv"));
    evaluations_.restore(rl::read_file(latest / "evaluations.csv"));
    losses_.restore(rl::read_file(latest / "losses.csv"));
    if (hooks_.restore_file)
      for (const auto& entry : fs::directory_iterator(latest)) {
        const std::string name = entry.path().filename().string();
        if (name != "state.bin" && name != "replay.bin" && name != "episodes.csv" && name != "evaluations.csv" &&
            name != "losses.csv" && name != "MANIFEST")
          hooks_.restore_file(name, rl::read_file(entry.path()));
      }
    ++s_.resumes;
    resumed = true;
    if (!run_.quiet) fmt::print("resuming {} from its checkpoint at step {}\n", folder_.path().string(), s_.step);
  }
  checkpoints_.remove_temporaries();
  return resumed;
}

void Loop::start_episode() {
  task_->reset(rng_.env);
  std::fill(s_.ou.begin(), s_.ou.end(), 0.0);
  if (!hooks_.collect_every_step)
    s_.collecting_with_target = hooks_.collect_with_target ? hooks_.collect_with_target(s_.episode) : false;
}

// (act): uniform in [-1, 1]^n during the random steps, then the behaviour actor plus exploration noise.
void Loop::act() {
  const std::vector<double>& o = task_->observation();
  for (int i = 0; i < obs_dim_; ++i)
    obs_f_[i] = static_cast<float>(o[i]);
  if (s_.step < cfg_.random_steps) {
    for (auto& a : action_) a = static_cast<float>(rng_.exploration.uniform(-1.0, 1.0));
    return;
  }
  if (hooks_.collect_every_step && hooks_.collect_with_target)
    s_.collecting_with_target = hooks_.collect_with_target(s_.step);
  for (int i = 0; i < obs_dim_; ++i) obs_column_(i, 0) = obs_f_[i];
  rl::nn::Mlp& behaviour = s_.collecting_with_target ? agent_.actor_target() : agent_.actor();
  const rl::nn::MatrixMap pi = behaviour.forward(obs_column_);
  for (int i = 0; i < act_dim_; ++i) {
    auto& n = s_.ou[i];
    if (cfg_.exploration == Exploration::kOu) n += -cfg_.ou_theta * n + cfg_.ou_sigma * rng_.exploration.normal();
    else n = cfg_.exploration_noise * rng_.exploration.normal();
    action_[i] = std::clamp(pi(i, 0) + static_cast<float>(n), -1.0f, 1.0f);
  }
}

// (step): the task at max_action * a; the next observation, checked with --check-finite.
rl::StepResult Loop::step() {
  for (int i = 0; i < act_dim_; ++i)
    env_action_[i] =
        static_cast<double>(action_[i]) * max_action_[i];
  const rl::StepResult r = task_->step(std::span<const double>(env_action_));
  ++s_.step;
  ++s_.episode_length;
  s_.episode_return += r.reward;
  const std::vector<double>& o2 = task_->observation();
  for (int i = 0; i < obs_dim_; ++i)
    next_obs_f_[i] = static_cast<float>(o2[i]);
  if (s_.step == poison_at_) next_obs_f_[0] = std::numeric_limits<float>::quiet_NaN();
  if (cfg_.check_finite && diverged_.empty())
    if (const auto i = first_not_finite(next_obs_f_); i >= 0)
      diverged_ = fmt::format("the observation of {} has {} at entry {} after environment step {}", cfg_.task,
                              next_obs_f_[i], i, s_.step);
  return r;
}

void Loop::store(const rl::StepResult& r) {
  // (store): a time-limit end is not terminal, unless --timeout-terminal says so.
  const bool terminal = r.terminated || (r.truncated && cfg_.timeout_terminal);
  buffer_.add(obs_f_, action_, static_cast<float>(r.reward), next_obs_f_, terminal, r.truncated);
}

// (learn): `iterations` gradient steps, each on a fresh minibatch.
void Loop::learn(std::int64_t iterations) {
  const AddElapsed timing(update_seconds_);
  for (std::int64_t k = 0; k < iterations && diverged_.empty(); ++k) {
    buffer_.sample(cfg_.batch_size, rng_.replay, batch_);
    const TrainStats stats = hooks_.train ? hooks_.train(batch_) : agent_.train(batch_);
    if (cfg_.check_finite && !std::isfinite(stats.critic_loss))
      diverged_ = fmt::format("the critic loss is {} at gradient step {} (environment step {})", stats.critic_loss,
                              agent_.iterations(), s_.step);
    if (stats.actor_updated) s_.last_actor_loss = static_cast<double>(stats.actor_loss);
    if (agent_.iterations() % cfg_.log_losses_every == 0)
      losses_.row(s_.step, stats.critic_loss, s_.last_actor_loss, stats.q_mean, agent_.iterations());
  }
}

// The episode's row, its updates with train_schedule = episode, and the next episode.
void Loop::end_episode(const rl::StepResult& r) {
  const char* actor = s_.step <= cfg_.random_steps ? "random"
                      : hooks_.collect_every_step  ? "mixed"
                      : (s_.collecting_with_target ? "target" : "online");
  episodes_.row(s_.step, s_.episode, actor, s_.episode_return, s_.episode_length, int(r.terminated));
  if (cfg_.train_schedule == TrainSchedule::kEpisode && s_.step > cfg_.learning_starts) learn(s_.episode_length);
  ++s_.episode;
  s_.episode_return = 0;
  s_.episode_length = 0;
  start_episode();
}

// Both actors' parameters, checked before each evaluation (a NaN there would be evaluated otherwise).
void Loop::check_actors() {
  for (auto [net, name] :
       {std::pair<rl::nn::Mlp*, const char*>{&agent_.actor(), "actor"}, {&agent_.actor_target(), "actor_target"}})
    if (std::string what = not_finite_parameter(*net, name); !what.empty()) {
      diverged_ = fmt::format("the parameter {} at environment step {}", what, s_.step);
      return;
    }
}

// Deterministic episodes of one actor on the evaluator's copies, their start states from `rng`.
std::vector<rl::EpisodeResult> Loop::evaluate_actor(rl::nn::Mlp& actor, rl::Rng& rng) {
  return evaluator_.run(
      [&](Eigen::Map<const Eigen::MatrixXf> obs, Eigen::Map<Eigen::MatrixXf> act) {
        const rl::nn::MatrixMap a = actor.forward(obs);
        for (Eigen::Index j = 0; j < act.cols(); ++j)
          for (Eigen::Index i = 0; i < act.rows(); ++i)
            act(i, j) = static_cast<float>(static_cast<double>(a(i, j)) * max_action_[i]);
      },
      rng, (cfg_.store_eval || cfg_.eval_in_budget) ? &sink_ : nullptr);
}

// (evaluate): the online actor, then the target actor; the means; then the hook, after_evaluation.
void Loop::evaluate() {
  const AddElapsed timing(eval_seconds_);
  auto mean_of = [](const std::vector<rl::EpisodeResult>& r) {
    std::vector<double> returns;
    for (const auto& e : r) returns.push_back(e.ret);
    return rl::stats::summarize(returns).mean;
  };
  rl::Rng paired_rng = rng_.evaluation;  // the start states of the online episodes, for --paired-evaluation
  const auto online = evaluate_actor(agent_.actor(), rng_.evaluation);
  for (std::size_t i = 0; i < online.size(); ++i)
    evaluations_.row(s_.step, "online", i, online[i].ret, online[i].length);
  std::vector<rl::EpisodeResult> target;
  if (cfg_.eval_target) {
    target = evaluate_actor(agent_.actor_target(), cfg_.paired_evaluation ? paired_rng : rng_.evaluation);
    for (std::size_t i = 0; i < target.size(); ++i)
      evaluations_.row(s_.step, "target", i, target[i].ret, target[i].length);
  }
  s_.last_online_mean = mean_of(online);  // the reported means: every episode
  s_.last_target_mean = mean_of(target);
  s_.best_online_mean = std::max(s_.best_online_mean, s_.last_online_mean);
  if (cfg_.keep_best) keep_best();
  if (!hooks_.after_evaluation) return;
  if (online.size() == static_cast<std::size_t>(cfg_.eval_episodes))
    return hooks_.after_evaluation(s_.step, online, target);
  auto first = [&](const std::vector<rl::EpisodeResult>& r) {  // the hook's sample: the first eval_episodes
    return std::vector<rl::EpisodeResult>(r.begin(),
                                          r.begin() + std::min<std::ptrdiff_t>(cfg_.eval_episodes, std::ssize(r)));
  };
  hooks_.after_evaluation(s_.step, first(online), first(target));
}

void Loop::save_outputs(const fs::path& dir) const {
  rl::write_file_atomic(dir / "episodes.csv", episodes_.str());
  rl::write_file_atomic(dir / "evaluations.csv", evaluations_.str());
  rl::write_file_atomic(dir / "losses.csv", losses_.str());
  if (hooks_.files)
    for (const auto& [name, text] : hooks_.files()) rl::write_file_atomic(dir / name, text);
}

// (checkpoint): everything needed to continue bit for bit, then the outputs so far.
void Loop::write_checkpoint() {
  ++s_.checkpoints;
  const double saved_seconds = s_.seconds;
  s_.seconds = elapsed();
  checkpoints_.write(s_.step, [&](const fs::path& tmp) {
    checkpoint_.save(tmp / "state.bin");
    static int written_here = 0;
    if (++written_here == crash_in_checkpoint()) std::raise(SIGKILL);  // a kill in the middle of a checkpoint
    if (term_in_checkpoint() > 0 && written_here >= term_in_checkpoint()) std::raise(SIGTERM);
    rl::nn::save_tensors(tmp / "replay.bin", buffer_.tensors());
    save_outputs(tmp);
  });
  s_.seconds = saved_seconds;
  save_outputs(folder_.path());  // the results so far, for plots of a run in progress
}

// (keep): both actors as they are now, in the network file format, to watch or evaluate later. Each
// file is written atomically, so a resumed run that passes the step again writes the same bytes.
void Loop::keep_actors() const {
  const fs::path dir = folder_.file("actors") / fmt::format("step_{}", s_.step);
  fs::create_directories(dir);
  rl::nn::save_tensors(dir / "actor.bin", rl::nn::network_tensors(agent_.actor(), "actor."));
  rl::nn::save_tensors(dir / "actor_target.bin", rl::nn::network_tensors(agent_.actor_target(), "actor_target."));
}

// (evaluate) with --keep-best: the target actor, if this evaluation's target mean beats every earlier
// one. The best so far is read back from best/evaluation.json, not from the checkpoint: a resumed
// run replays the same evaluations, so it writes what an uninterrupted run writes. The actor is
// written before the JSON, so a kill between the two leaves an older mean, which the replay beats.
void Loop::keep_best() const {
  const fs::path dir = folder_.file("best"), info = dir / "evaluation.json";
  if (fs::exists(info) &&
      !(s_.last_target_mean > nlohmann::json::parse(rl::read_file(info)).at("target_mean").get<double>()))
    return;
  fs::create_directories(dir);
  rl::nn::save_tensors(dir / "actor_target.bin", rl::nn::network_tensors(agent_.actor_target(), "actor_target."));
  const nlohmann::ordered_json j = {
      {"step", s_.step}, {"target_mean", s_.last_target_mean}, {"online_mean", s_.last_online_mean}};
  rl::write_file_atomic(info, j.dump(2) + "\n");
}

// The outputs, summary.json (last: it marks the run complete) and the final actors.
void Loop::finish(const std::string& algo) {
  if (term_in_final_write()) std::raise(SIGTERM);  // the run is done: a stop now changes nothing
  save_outputs(folder_.path());
  nlohmann::json summary;
  summary["algorithm"] = algo;
  summary["task"] = cfg_.task;
  summary["environment_steps"] = s_.step;
  summary["gradient_steps"] = agent_.iterations();
  summary["evaluation_steps"] = s_.eval_steps;
  summary["episodes"] = s_.episode;
  summary["final_eval_online"] = s_.last_online_mean;
  summary["final_eval_target"] = s_.last_target_mean;
  summary["best_eval_online"] = s_.best_online_mean;
  summary["wall_seconds"] = elapsed();
  summary["steps_per_second"] = static_cast<double>(s_.step) / elapsed();
  summary["resumed"] = s_.resumes;
  // This process only (a resumed run counts from its resume): the share of wall time in updates.
  summary["update_seconds"] = update_seconds_;
  summary["evaluation_seconds"] = eval_seconds_;
  if (!diverged_.empty()) summary["diverged"] = diverged_;  // a result, not a fault: the run is complete
  if (hooks_.summary) hooks_.summary(summary);
  if (diverged_.empty()) {  // the final policies, to watch or evaluate again (nn/serialize.hpp's format)
    rl::nn::save_tensors(folder_.file("actor.bin"), rl::nn::network_tensors(agent_.actor(), "actor."));
    rl::nn::save_tensors(folder_.file("actor_target.bin"),
                         rl::nn::network_tensors(agent_.actor_target(), "actor_target."));
  }
  folder_.save("summary.json", summary);
  // A finished run needs no checkpoint; a diverged one keeps its last good ones.
  if (diverged_.empty()) fs::remove_all(folder_.file("checkpoints"));
}

void add_loop_settings(rl::Cli& cli, LoopConfig& cfg) {
  cli.setting("--task", cfg.task, "one of the six MuJoCo tasks")->check(rl::one_of(rl::task_names()));
  cli.setting("--total-timesteps", cfg.total_timesteps,
              "environment steps (evaluation steps not counted, unless --eval-in-budget)")
      ->check(rl::in_range(1, 1e9));
  cli.setting("--random-steps", cfg.random_steps, "uniform random actions for the first steps")->check(rl::at_least(0));
  cli.setting("--learning-starts", cfg.learning_starts, "environment steps before the first gradient step")
      ->check(rl::at_least(0));
  cli.setting("--buffer-size", cfg.buffer_size, "replay buffer capacity (first in, first out)")
      ->check(rl::in_range(1, 1e8));
  cli.setting("--batch-size", cfg.batch_size, "transitions per gradient step")->check(rl::in_range(1, 65536));
  cli.choice("--exploration", cfg.exploration, {{"gaussian", Exploration::kGaussian}, {"ou", Exploration::kOu}},
             "exploration noise: gaussian, N(0, exploration_noise^2); or ou, Ornstein-Uhlenbeck");
  cli.setting("--exploration-noise", cfg.exploration_noise, "sigma of the exploration noise ([-1, 1] units)")
      ->check(rl::in_range(0, 10));
  cli.setting("--ou-theta", cfg.ou_theta, "Ornstein-Uhlenbeck mean reversion (original DDPG)")
      ->check(rl::in_range(0, 1));
  cli.setting("--ou-sigma", cfg.ou_sigma, "Ornstein-Uhlenbeck noise scale (original DDPG)")->check(rl::in_range(0, 10));
  cli.choice("--train-schedule", cfg.train_schedule,
             {{"step", TrainSchedule::kStep}, {"episode", TrainSchedule::kEpisode}},
             "step: one update per environment step; episode: as many updates as the episode had steps, at its end");
  cli.flag_setting("--timeout-terminal", cfg.timeout_terminal,
                   "store time-limit ends as terminal (errata 9); the default bootstraps through them");
  cli.flag_setting("--contact-forces", cfg.contact_forces,
                   "Ant: compute cfrc_ext with mj_rnePostConstraint, as v2 on MuJoCo 1.50 did (chapter 05)");
  cli.setting("--eval-freq", cfg.eval_freq, "environment steps between evaluations")->check(rl::at_least(1));
  cli.setting("--eval-episodes", cfg.eval_episodes, "deterministic episodes per actor per evaluation")
      ->check(rl::in_range(1, 10000));
  cli.setting("--report-episodes", cfg.report_episodes,
              "episodes per actor per evaluation for the reported curve, at least --eval-episodes (0: --eval-episodes)")
      ->check(rl::in_range(0, 10000));
  cli.flag_setting("--eval-target", cfg.eval_target, "also evaluate the target actor (Appendix C)");
  cli.flag_setting("--eval-in-budget", cfg.eval_in_budget,
                   "count evaluation steps towards --total-timesteps (errata 9); the default does not");
  cli.flag_setting("--store-eval", cfg.store_eval,
                   "store evaluation transitions in the replay buffer (errata 9); the default does not");
  cli.flag_setting("--paired-evaluation", cfg.paired_evaluation,
                   "evaluate both actors from the same start states (default: independent streams)");
  cli.setting("--eval-threads", cfg.eval_threads,
              "threads stepping the evaluation copies (results do not depend on it)")
      ->check(rl::in_range(1, 256));
  cli.setting("--checkpoint-freq", cfg.checkpoint_freq, "environment steps between checkpoints")
      ->check(rl::at_least(1));
  cli.setting("--log-losses-every", cfg.log_losses_every, "gradient steps between rows of losses.csv")
      ->check(rl::at_least(1));
  cli.setting("--backend", cfg.backend, rl::nn::kBackendHelp)->check(rl::nn::backend_check());
  cli.setting("--save-actors-at", cfg.save_actors_at,
              "environment steps at which to keep both actors, in actors/step_<N>/ (actor.bin, actor_target.bin)")
      ->check(rl::in_range(1, 1e9));
  cli.flag_setting("--keep-best", cfg.keep_best,
                   "keep the target actor of the best evaluation so far (by its mean), in best/actor_target.bin, with "
                   "best/evaluation.json (step, means); needs --eval-target");
  cli.flag_setting(
      "--check-finite", cfg.check_finite,
      "end the run as diverged (exit 4) at a NaN or infinity in an observation, a critic loss or an actor");
}

void check_loop_config(const LoopConfig& cfg) {
  if (cfg.report_episodes != 0 && cfg.report_episodes < cfg.eval_episodes)
    throw rl::UsageError(fmt::format("--report-episodes {} is below --eval-episodes {}; allowed: 0 or >= {}",
                                     cfg.report_episodes, cfg.eval_episodes, cfg.eval_episodes));
  if (cfg.keep_best && !cfg.eval_target)
    throw rl::UsageError("--keep-best keeps the best evaluated target actor; allowed only with --eval-target");
  if (cfg.buffer_size < cfg.batch_size)
    throw rl::UsageError(fmt::format("--buffer-size {} is smaller than --batch-size {}; allowed: >= batch size",
                                     cfg.buffer_size, cfg.batch_size));
}

}  // namespace ch06
