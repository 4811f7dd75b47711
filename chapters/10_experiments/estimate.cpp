// The throughput model of plan --estimate.
#include "10_experiments/estimate.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "10_experiments/experiment.hpp"
#include "core/error.hpp"
#include "io/process.hpp"

namespace ch10 {
namespace fs = std::filesystem;
namespace {

// `key = value` lines of a config.toml text.
std::map<std::string, std::string> settings_of(const std::string& toml) {
  std::map<std::string, std::string> out;
  std::istringstream in(toml);
  for (std::string line; std::getline(in, line);)
    if (const auto eq = line.find(" = "); eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
  return out;
}

// "[400, 300]" and 100 -> "400-300/100": the network and batch the training speed depends on.
std::string network_key(const std::map<std::string, std::string>& s) {
  std::string hidden = s.at("hidden");
  hidden.erase(std::remove_if(hidden.begin(), hidden.end(), [](char c) { return c == '[' || c == ']' || c == ' '; }),
               hidden.end());
  std::replace(hidden.begin(), hidden.end(), ',', '-');
  return hidden + "/" + s.at("batch_size");
}

// The command of a run without its seed and folder: runs that differ only there have the same settings.
std::string command_without_seed(const Run& run, const fs::path& bin) {
  std::string command = (bin / run.executable).string();
  for (std::size_t i = 0; i < run.args.size(); ++i) {
    if (run.args[i] == "--seed" || run.args[i] == "--out") ++i;  // skip the flag and its value
    else if (run.args[i] != "--quiet") command.append(" ").append(rl::shell_quote(run.args[i]));
  }
  return command;
}

fs::path table_file() { return fs::path(RL_SOURCE_DIR) / "chapters" / "10_experiments" / "throughput.toml"; }

}  // namespace

std::map<std::string, std::string> dry_run(const Run& run, const fs::path& bin) {
  static std::map<std::string, std::map<std::string, std::string>> cache;
  const std::string command = command_without_seed(run, bin);
  if (!cache.count(command)) {
    const rl::CommandOutput r = rl::run_command(command + " --out /nonexistent/ch10-dry-run --dry-run");
    if (r.status != 0)
      throw rl::UsageError(fmt::format("{} ({}): {}", run.dir.string(), run.executable,
                                       r.text.substr(0, r.text.find('\n'))));
    cache[command] = settings_of(r.text);
  }
  return cache[command];
}

std::vector<Estimate> estimate(const std::vector<Run>& runs, const fs::path& bin) {
  const fs::path file = table_file();
  toml::table table;
  try {
    table = toml::parse(read_ascii_toml(file), file.string());
  } catch (const toml::parse_error& e) {
    throw rl::UsageError(
        fmt::format("{}: {} (run bash scripts/throughput.sh to measure it)", file.string(), e.description()));
  }
  std::vector<Estimate> out;
  for (const auto& run : runs) {
    const auto s = dry_run(run, bin);
    // A network the table does not have (a smoke run's 16-16) takes the slowest measured network's
    // rate on the task: an upper bound for a smaller network.
    std::string net = network_key(s);
    if (!table["train"][net][run.task]) {
      double slowest = 0;
      if (const toml::table* nets = table["train"].as_table())
        for (const auto& [key, rates] : *nets) {
          const auto r = table["train"][key.str()][run.task].value<double>();
          if (r && (slowest == 0 || *r < slowest)) {
            slowest = *r;
            net = std::string(key.str());
          }
        }
    }
    const auto train = table["train"][net][run.task].value<double>();
    const auto eval = table["evaluate"][run.task].value<double>();
    if (!train || !eval)
      throw rl::UsageError(fmt::format("{} has no throughput for network {} on {}; measure it with bash "
                                       "scripts/throughput.sh",
                                       file.string(), net, run.task));
    const double steps = static_cast<double>(run.total_timesteps);
    const double evaluations = std::floor(steps / std::stod(s.at("eval_freq"))) + 1;
    const double actors = s.at("eval_target") == "true" ? 2 : 1;
    const double episodes = std::max(std::stod(s.at("eval_episodes")), std::stod(s.at("report_episodes")));
    Estimate e;
    e.train_seconds = steps / *train;
    e.eval_seconds = evaluations * actors * episodes * 1000.0 / *eval;
    e.seconds = e.train_seconds + e.eval_seconds;
    out.push_back(e);
  }
  return out;
}

int print_estimate(const std::vector<Run>& runs, const fs::path& bin) {
  const auto estimates = estimate(runs, bin);
  double total = 0, longest = 0, eval = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    fmt::print("{}\t{:.2f} CPU-hours\n", runs[i].dir.string(), estimates[i].seconds / 3600);
    total += estimates[i].seconds;
    eval += estimates[i].eval_seconds;
    longest = std::max(longest, estimates[i].seconds);
  }
  fmt::print("{} runs: {:.1f} CPU-hours in all ({:.0f}% of it evaluation), the longest run {:.1f} hours; "
             "on 2 cores about {:.1f} hours. An upper bound: every evaluation episode is counted at 1,000 steps "
             "(throughput measured two runs at a time, {}).\n",
             runs.size(), total / 3600, total > 0 ? 100 * eval / total : 0.0, longest / 3600, total / 3600 / 2,
             table_file().filename().string());
  return 0;
}

}  // namespace ch10
