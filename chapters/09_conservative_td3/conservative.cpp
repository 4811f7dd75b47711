// Chapter 09's settings, and the conservative rule as hooks of the off-policy loop: which actor
// collects, the swap test after each evaluation, its row of swaps.csv, and its state in the checkpoint.
#include "09_conservative_td3/conservative.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "stats/criterion_settings.hpp"

namespace ch09 {

void add_conservative_settings(rl::Cli& cli, ConservativeConfig& cons) {
  // The loop's evaluations are the test's samples: this program's --help adds that to the loop's own
  // text (chapter 06's loop knows nothing of the test). The loop's settings must be registered first.
  for (const auto& [flag, role] : {std::pair{"--eval-episodes", ": the swap test's sample (each side)"},
                                   std::pair{"--report-episodes", "; the first --eval-episodes are the swap test's"}}) {
    CLI::Option* option = cli.app().get_option(flag);
    option->description(option->get_description() + role);
  }
  rl::stats::add_criterion_settings(cli, cons.criterion, cons.range);  // the test: --criterion ... --range
  cli.setting("--swap-start", cons.swap_start,
              "environment steps before the first swap test; the target actor is averaged as in TD3 until then")
      ->check(rl::at_least(0));
  cli.setting("--max-steps-without-swap", cons.max_steps_without_swap,
              "steps without a swap before the parameter-noise escape, online <- target + noise (0: never)")
      ->check(rl::at_least(0));
  cli.setting("--param-noise", cons.param_noise,
              "sigma of the escape's parameter noise (errata 6: the authors' code's 0.01, not the text's 1)")
      ->check(rl::in_range(0, 10));
  cli.setting("--trust-region", cons.trust_region,
              "lambda of the trust-region term lambda * ||pi(s) - pi_target(s)||^2 in the actor loss (9.7)")
      ->check(rl::in_range(0, 1e6));
  cli.choice("--collect", cons.collect,
             {{"alternate", Collect::kAlternate},
              {"alternate-step", Collect::kAlternateStep},
              {"online", Collect::kOnline},
              {"target", Collect::kTarget}},
             "which actor collects data: alternate (per episode), alternate-step, online or target");
  cli.flag_setting("--swap-critic", cons.swap_critic, "also hard-copy the critics into their targets on a swap");
  cli.flag_setting("--escape-on-tie", cons.escape_on_tie,
                   "escape on schedule even when both actors scored the same return on every test episode (off: such a "
                   "tie restarts the escape's clock)");
}

void check_conservative_config(ConservativeConfig& cons, const ch06::LoopConfig& loop) {
  rl::stats::set_range(cons.criterion, cons.range);
  const std::string& name = cons.criterion.name;
  if (name == "bernstein" && !(cons.range[1] > cons.range[0]))
    throw rl::UsageError("--criterion bernstein needs --range LO,HI with LO < HI (the returns' known range)");
  if (name == "paired" && !loop.paired_evaluation)
    throw rl::UsageError("--criterion paired needs --paired-evaluation (both actors on the same start states)");
  if (!loop.eval_target) throw rl::UsageError("--no-eval-target: the swap test needs the target actor's returns");
  if (loop.eval_episodes < 2 && name != "mean" && name != "bootstrap")
    throw rl::UsageError(fmt::format("--eval-episodes {}: the {} criterion needs at least 2; allowed: >= 2",
                                     loop.eval_episodes, name));
}
namespace {

std::string number(std::optional<double> x) {
  if (!x || std::isnan(*x)) return "";  // undefined (for example no t distribution): an empty field
  return fmt::format("{}", *x);
}

}  // namespace

bool flat_tie(const rl::stats::Decision& d) {
  return d.online.n > 0 && d.online.std == 0 && d.target.std == 0 && d.online.mean == d.target.mean;
}

ConservativeRule::ConservativeRule(const ConservativeConfig& config, ch06::Agent& agent, std::uint64_t seed)
    : config_(config),
      agent_(agent),
      noise_rng_(rl::Rng::stream(seed, "param_noise")),
      bootstrap_rng_(rl::Rng::stream(seed, "bootstrap")),
      swaps_table_({"step", "criterion", "n_online", "n_target", "mean_online", "mean_target", "std_online",
                    "std_target", "statistic", "dof", "p_value", "swap", "escape"}) {}

void ConservativeRule::after_evaluation(std::int64_t step, const std::vector<rl::EpisodeResult>& online,
                                        const std::vector<rl::EpisodeResult>& target) {
  if (step < config_.swap_start) {  // warm-up: the target actor follows Polyak averaging
    last_change_ = step;
    return;
  }
  testing_ = true;  // from now on the target actor changes only by swaps (train(), (9.5))
  std::vector<double> x, y;
  for (const auto& e : online) x.push_back(e.ret);
  for (const auto& e : target) y.push_back(e.ret);
  const rl::stats::Decision d = rl::stats::decide(x, y, config_.criterion, bootstrap_rng_);
  ++tests_;
  // With --no-escape-on-tie, two actors that score the same on every episode give no reason to escape.
  if (!config_.escape_on_tie && flat_tie(d)) last_change_ = step;
  const Outcome outcome = conservative_step(d.swap, step, last_change_, config_.max_steps_without_swap,
                                            config_.param_noise, agent_.actor(), agent_.actor_target(), noise_rng_);
  if (outcome == Outcome::kSwap) {
    ++swaps_;
    if (config_.swap_critic)  // every critic into its target too (Appendix D's "critic updated periodically")
      for (const ch06::CriticPair& c : agent_.critics()) ch06::hard_copy(*c.target, *c.online);
  }
  if (outcome == Outcome::kEscape) ++escapes_;
  swaps_table_.row(step, d.criterion, d.online.n, d.target.n, d.online.mean, d.target.mean, d.online.std,
                   d.target.std, number(d.statistic), number(d.dof), number(d.p_value), int(d.swap),
                   int(outcome == Outcome::kEscape));
}

ch06::LoopHooks ConservativeRule::hooks() {
  ch06::LoopHooks h;
  if (config_.collect != Collect::kOnline) {
    h.collect_every_step = config_.collect == Collect::kAlternateStep;
    const Collect mode = config_.collect;
    // The authors' code starts with the target actor and alternates at every reset.
    h.collect_with_target = [mode](std::int64_t n) { return mode == Collect::kTarget || n % 2 == 0; };
  }
  h.train = [this](const rl::Batch& b) { return train(b); };
  h.after_evaluation = [this](std::int64_t step, const std::vector<rl::EpisodeResult>& online,
                              const std::vector<rl::EpisodeResult>& target) { after_evaluation(step, online, target); };
  h.checkpoint = [this](rl::CheckpointState& state) {
    state.rng("ctd3.param_noise", noise_rng_);
    state.rng("ctd3.bootstrap", bootstrap_rng_);
    state.i64("ctd3.last_change", last_change_);
    state.i64("ctd3.swaps", swaps_);
    state.i64("ctd3.escapes", escapes_);
    state.i64("ctd3.tests", tests_);
    state.boolean("ctd3.testing", testing_);
  };
  h.files = [this] { return std::vector<std::pair<std::string, std::string>>{{"swaps.csv", swaps_table_.str()}}; };
  h.restore_file = [this](const std::string& name, const std::string& text) {
    if (name == "swaps.csv") swaps_table_.restore(text);
  };
  h.summary = [this](nlohmann::json& s) {
    s["swap_tests"] = tests_;
    s["swaps"] = swaps_;
    s["escapes"] = escapes_;
    s["criterion"] = config_.criterion.name;
    s["confidence"] = config_.criterion.confidence;
  };
  return h;
}

}  // namespace ch09
