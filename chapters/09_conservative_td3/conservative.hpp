// Conservative policy gradients (the paper's Algorithm 5 and Section 5, errata 14): on top of any
// base agent (TD3 or DDPG), the target actor changes only by a hard swap theta- <- theta, made
// when a statistical test on fresh evaluation episodes says the online actor is better with
// confidence 1 - delta; the test runs at every evaluation (every eval_freq steps) from swap_start
// on. Before swap_start the target actor follows Polyak averaging, as in the base algorithm.
// Heuristics of Appendix D: a trust-region term in the actor loss, and a parameter-noise escape
// (online <- target + N(0, sigma^2) per parameter) after max_steps_without_swap steps with no swap.
//
//   ConservativeRule rule(cfg, agent, seed);
//   ch06::train(loop, agent, folder, run, "ctd3", rule.hooks());   // writes swaps.csv too
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "06_ddpg/agent.hpp"
#include "06_ddpg/train_loop.hpp"
#include "io/csv.hpp"
#include "stats/swap_test.hpp"

namespace ch09 {

// Which actor plays the training episodes (--collect): the two in turn, one episode each or one
// step each, or one of them always.
enum class Collect { kAlternate, kAlternateStep, kOnline, kTarget };

// Chapter 09's settings. Each one's documentation is its --help text, in add_conservative_settings
// (one doc per setting; the values the paper and the authors' code use are in the README).
struct ConservativeConfig {
  rl::stats::CriterionConfig criterion;  // its range is set from `range` by check_conservative_config
  std::vector<double> range = {0.0, 0.0};
  std::int64_t swap_start = 10000;
  std::int64_t max_steps_without_swap = 20000;
  double param_noise = 0.01;
  double trust_region = 0.0;
  Collect collect = Collect::kAlternate;
  bool swap_critic = false;
  bool escape_on_tie = true;
};

// Registers the settings above on the command line (flag names from docs/interfaces.md), after
// ch06::add_loop_settings: it also says in --help which loop settings the test takes its samples from.
void add_conservative_settings(rl::Cli& cli, ConservativeConfig& cons);

// After parsing: copies --range into the criterion, then refuses, one UsageError each, the settings
// that contradict each other or the loop's (a criterion without what it needs).
void check_conservative_config(ConservativeConfig& cons, const ch06::LoopConfig& loop);

// What one test did to the actors.
enum class Outcome { kKeep, kSwap, kEscape };

// Exercise 9.2 (solutions/09_conservative_td3/conservative_step.cpp), eqs. (9.5)-(9.6): after a
// test at environment step `step`, swap (target <- online, bit for bit) if `swap`; otherwise, if
// max_steps_without_swap > 0 and at least that many steps have passed since `last_change`, reset
// the online actor to the target and add N(0, param_noise^2) to every parameter. Either change
// sets last_change = step.
Outcome conservative_step(bool swap, std::int64_t step, std::int64_t& last_change, std::int64_t max_steps_without_swap,
                          double param_noise, rl::nn::Mlp& actor, rl::nn::Mlp& actor_target, rl::Rng& noise_rng);

// A tie without spread: both actors' test episodes all returned the same value (chapter 09's lock:
// a target that scores 1000 on every InvertedPendulum episode against an online actor that does too).
// With escape_on_tie off, such a test restarts the escape's clock.
bool flat_tie(const rl::stats::Decision& d);

// The trust-region actor step (Section 5's heuristic (i)): one Adam step of the actor on
//   -(1/B) sum Q(s, pi(s)) + lambda (1/B) sum ||pi(s) - anchor(s)||^2,   anchor = the target actor,
// through `critic`. The chain rule of chapter 06's actor_update with one more term in dLoss/da,
// (2 lambda / B)(pi(s) - anchor(s)): eq. (9.7). Returns the whole loss. `scratch` holds the two
// buffers the plain step does not need (opt.dq holds dLoss/dQ, as there).
struct TrustRegionScratch {
  ch06::Matrix da, anchor;
};
float trust_region_actor_update(rl::nn::Mlp& actor, ch06::ActorOptimizer& opt, ch06::Critic& critic,
                                rl::nn::Mlp& anchor, const ch06::Matrix& s, double lambda,
                                TrustRegionScratch& scratch);

class ConservativeRule {
 public:
  ConservativeRule(const ConservativeConfig& config, ch06::Agent& agent, std::uint64_t seed);
  ch06::LoopHooks hooks();
  // One gradient step: Algorithm 5, lines 8-10, on the base agent's parts (conservative_update.cpp).
  ch06::TrainStats train(const rl::Batch& batch);
  std::int64_t swaps() const { return swaps_; }
  std::int64_t escapes() const { return escapes_; }

 private:
  void after_evaluation(std::int64_t step, const std::vector<rl::EpisodeResult>& online,
                        const std::vector<rl::EpisodeResult>& target);
  ConservativeConfig config_;
  ch06::Agent& agent_;
  rl::Rng noise_rng_, bootstrap_rng_;
  rl::CsvTable swaps_table_;
  std::int64_t last_change_ = 0, swaps_ = 0, escapes_ = 0, tests_ = 0;
  bool testing_ = false;  // swap_start reached: the target actor has stopped Polyak averaging
  TrustRegionScratch scratch_;
};

}  // namespace ch09
