// The conservative rule as hooks of the off-policy loop: which actor collects, the swap test after
// each evaluation, its row of swaps.csv, and its state in the checkpoint.
#include "09_conservative_td3/conservative.hpp"

#include <cmath>

namespace ch09 {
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
                    "std_target", "statistic", "dof", "p_value", "swap", "escape"}) {
  agent_.set_trust_region(config_.trust_region);
}

void ConservativeRule::after_evaluation(std::int64_t step, const std::vector<rl::EpisodeResult>& online,
                                        const std::vector<rl::EpisodeResult>& target) {
  if (step < config_.swap_start) {  // warm-up: the target actor follows Polyak averaging
    last_change_ = step;
    return;
  }
  if (!testing_) {
    testing_ = true;
    agent_.set_actor_target_polyak(false);  // from now on the target changes only by swaps
  }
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
    if (config_.swap_critic) agent_.copy_critics_to_targets();
  }
  if (outcome == Outcome::kEscape) ++escapes_;
  swaps_table_.row(step, d.criterion, d.online.n, d.target.n, d.online.mean, d.target.mean, d.online.std,
                   d.target.std, number(d.statistic), number(d.dof), number(d.p_value), int(d.swap),
                   int(outcome == Outcome::kEscape));
}

ch06::LoopHooks ConservativeRule::hooks() {
  ch06::LoopHooks h;
  if (config_.collect != "online") {
    h.collect_every_step = config_.collect == "alternate-step";
    const std::string mode = config_.collect;
    // The authors' code starts with the target actor and alternates at every reset.
    h.collect_with_target = [mode](std::int64_t n) { return mode == "target" || n % 2 == 0; };
  }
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
