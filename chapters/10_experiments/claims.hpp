// The paper's claims of Section 5.3, judged by the rules that chapter 10 fixed before the `here`
// runs were collected ("What counts as reproduced"), and the power of those rules.
//
//   judge_claims(experiment, facts)   figure3: the baseline check, claims 1, 2, 3, 4 and 5a
//                                     figure4: claim 5b; other experiments: none
//   power_table(seeds, trials, seed)  how often the per-task rule says "reproduced" for a given
//                                     true effect (`ch10_experiments power`)
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "10_experiments/experiment.hpp"
#include "stats/robust.hpp"

namespace ch10 {

// The statistics of every collection: reproducible to the bit.
inline constexpr int kResamples = 10000;          // bootstrap resamples
inline constexpr std::uint64_t kBootstrapSeed = 1;
inline constexpr double kConfidence = 0.95;

// One seed of one variant and task, as the claims read it.
struct SeedFacts {
  std::uint64_t seed = 0;
  std::vector<double> reported;  // the evaluation means of the actor the algorithm stands for
                                 // (Conservative TD3's target, TD3's online actor), in order
  double sigma = 0;              // (10.4): the std of the last 100 training episodes
  bool failed = false;           // (10.9)
  std::int64_t last_swap = -1;   // Conservative TD3: the step of its last swap (-1: none)
  std::int64_t total_timesteps = 0;
};

// variant label (a group of `collect`: "td3-2018", "ctd3", "figure3/ctd3") -> task -> its seeds
using Facts = std::map<std::string, std::map<std::string, std::vector<SeedFacts>>>;

struct ClaimsReport {
  nlohmann::json json = nlohmann::json::object();
  std::string markdown;  // empty when the experiment makes no claim
};

// A verdict needs `planned_seeds` seeds on both sides (the scale's seeds): with fewer it is
// "incomplete", since a bootstrap over one or two seeds is (nearly) a point.
ClaimsReport judge_claims(const Experiment& e, const Facts& facts, std::size_t planned_seeds);

// An interval as results.json writes it: {"estimate", "low", "high"}.
nlohmann::json interval_json(const rl::stats::Interval& i);

// For d = 0, 0.5, 1, 1.5, 2, 3, 4: `seeds` seeds per algorithm drawn from N(d, 1) and N(0, 1), the
// probability of improvement's interval (10.3) computed as `collect` computes it, `trials` times; the
// fraction that says "reproduced" and "opposite", and what that gives for six tasks. A markdown table.
std::string power_table(int seeds, int trials, std::uint64_t seed);

}  // namespace ch10
