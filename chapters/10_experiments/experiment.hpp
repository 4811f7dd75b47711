// An experiment: a grid of runs of the chapter executables, read from a TOML file in
// experiments/, at one of three scales. plan() turns it into the list of runs, each an ordinary
// command line (`ch07_td3 --task Hopper --seed 1 ... --out DIR`) that can be rerun by hand.
//
//   experiment file                          plan(experiment, "smoke", root)
//   [[configuration]] (algorithm, settings)  for seed in seeds:              (seed-major: a
//   tasks, [[grid]] (varied settings)          for configuration, task,      partial sweep is
//   [scales.S] (seeds, steps, settings)          grid point: one Run          balanced)
//
// Settings are config-file keys (snake_case, as in a run's config.toml); a later source wins:
// configuration < scale < the scale's per-configuration settings < the grid point.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ch10 {

// Ordered (key, value as command-line text) pairs; a boolean's text is "true" or "false".
using Settings = std::vector<std::pair<std::string, std::string>>;

struct Configuration {
  std::string name;        // e.g. "ctd3"
  std::string executable;  // a chapter executable: ch06_ddpg, ch07_td3 or ch09_conservative_td3
  std::string algorithm;   // the run folder's first level, e.g. "ctd3"
  std::string variant;     // the run folder's third level, e.g. "ctd3" or "td3-2018"
  Settings settings;
};

struct GridAxis {
  std::string setting;              // e.g. "confidence"
  std::string short_name;           // e.g. "c": the variant becomes ctd3-c0.9
  std::vector<std::string> values;  // as command-line text
};

struct Scale {
  std::vector<std::uint64_t> seeds;
  std::map<std::string, std::int64_t> total_timesteps;  // per task
  Settings settings;                                    // for every configuration
  std::map<std::string, Settings> configuration_settings;
  std::map<std::string, std::vector<std::string>> grid;  // setting -> values replacing the grid's at this scale
};

struct Experiment {
  std::string name;   // the file's stem
  std::string title;
  std::string paper;  // which figures and tables of the paper it regenerates
  std::vector<std::string> uses;  // "EXPERIMENT" or "EXPERIMENT:CONFIGURATION": runs its collection also reads
  std::vector<std::string> tasks;
  std::vector<Configuration> configurations;
  std::vector<GridAxis> grid;
  std::map<std::string, double> thresholds;  // per task
  std::map<std::string, Scale> scales;       // "smoke", "here", "paper"
  std::map<std::string, std::map<std::string, double>> paper_table1;  // configuration -> task -> the paper's value
  std::map<std::string, double> normalization_random, normalization_reference;  // per task: scores 0 and 1
  // The failure rule (10.9): a run failed when its online actor's best evaluation never exceeds
  // random_mean + sigmas * random_std of its task. Empty maps: no rule (no run fails).
  double failure_sigmas = 0;
  std::map<std::string, double> failure_random_mean, failure_random_std;
  // The baseline check: per task, the published TD3's mean evaluation at `steps` (the TD3 paper's curves).
  struct Published {
    std::int64_t steps = 0;
    double mean = 0;
  };
  std::map<std::string, Published> published_td3;
  // The failure level of a task: random_mean + sigmas * random_std; -infinity without a rule.
  double failure_level(const std::string& task) const;
};

// One planned run.
struct Run {
  std::string configuration, task, variant, executable;
  std::uint64_t seed = 0;
  std::int64_t total_timesteps = 0;
  std::filesystem::path dir;      // ROOT/<experiment>/<scale>/<algorithm>/<task>/<variant>/seed<k>
  std::vector<std::string> args;  // after the executable's name; ends with --out DIR
  Settings settings;              // every setting the command line gives, merged
  std::string command() const;    // "executable args...", quoted for a shell
};

inline const std::vector<std::string>& scale_names() {
  static const std::vector<std::string> names = {"smoke", "here", "paper"};
  return names;
}

// The folder of the experiment files: $RL_EXPERIMENTS if set, else the source tree's.
std::filesystem::path experiments_dir();
std::vector<std::string> experiment_names();  // the stems of experiments_dir()/*.toml, sorted

// Reads experiments_dir()/NAME.toml. A missing or malformed file, an unknown key or a value of the
// wrong type is an rl::UsageError naming the file, the key and what is allowed.
Experiment load_experiment(const std::string& name);
Experiment load_experiment_file(const std::filesystem::path& file);
// The text of a TOML file of this chapter (an experiment, throughput.toml), refused with its line
// and column if it holds a byte that is not ASCII.
std::string read_ascii_toml(const std::filesystem::path& file);

// The runs of `scale` in seed-major order. `scale` must be one of scale_names() and present in
// the file (rl::UsageError otherwise).
std::vector<Run> plan(const Experiment& e, const std::string& scale, const std::filesystem::path& root);

}  // namespace ch10
