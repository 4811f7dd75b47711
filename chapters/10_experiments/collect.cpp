// Reading runs and reducing them to the experiment's numbers.
#include "10_experiments/collect.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "10_experiments/runner.hpp"
#include "io/atomic_file.hpp"
#include "stats/robust.hpp"

namespace ch10 {
namespace fs = std::filesystem;
namespace {

constexpr int kResamples = 10000;    // bootstrap resamples
constexpr std::uint64_t kSeed = 1;   // the bootstrap's seed: collections are reproducible
constexpr std::size_t kLastEpisodes = 100;  // Table 1: the last 100 training episodes
constexpr int kDdof = 0;             // numpy's std, as the paper's code computes it

// The rows of a CSV file as maps from column name to text.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::istringstream in(rl::read_file(file));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

struct SeedResult {
  std::uint64_t seed = 0;
  std::vector<std::int64_t> steps;            // evaluation steps
  std::vector<double> online, target;         // the mean return of each evaluation
  std::vector<double> training_returns;       // episodes.csv, in order
  bool diverged = false;
};

SeedResult read_run(const Run& run) {
  SeedResult r;
  r.seed = run.seed;
  std::map<std::int64_t, std::pair<double, int>> on, tg;
  for (const auto& row : read_csv(run.dir / "evaluations.csv")) {
    auto& m = row.at("actor") == "target" ? tg : on;
    auto& [sum, n] = m[std::stoll(row.at("step"))];
    sum += std::stod(row.at("return"));
    ++n;
  }
  for (const auto& [step, sn] : on) {
    r.steps.push_back(step);
    r.online.push_back(sn.first / sn.second);
    r.target.push_back(tg.count(step) ? tg[step].first / tg[step].second : std::nan(""));
  }
  for (const auto& row : read_csv(run.dir / "episodes.csv")) r.training_returns.push_back(std::stod(row.at("return")));
  r.diverged = nlohmann::json::parse(rl::read_file(run.dir / "summary.json")).contains("diverged");
  return r;
}

std::string fixed(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-"; }

nlohmann::json interval_json(const rl::stats::Interval& i) {
  return {{"estimate", i.estimate}, {"low", i.low}, {"high", i.high}};
}

}  // namespace

int collect(const Experiment& e, const std::string& scale, const fs::path& root) {
  const fs::path sweep = sweep_dir(root, e.name, scale);
  const fs::path out = sweep / "results";
  fs::create_directories(out);
  const auto runs = plan(e, scale, root);

  // (configuration, task) -> the seeds that are complete, in plan order.
  std::map<std::pair<std::string, std::string>, std::vector<SeedResult>> groups;
  nlohmann::json missing = nlohmann::json::array();
  for (const auto& run : runs) {
    if (!fs::exists(run.dir / "summary.json")) {
      missing.push_back(fs::relative(run.dir, root).generic_string());
      continue;
    }
    groups[{run.configuration + (run.variant == "" ? "" : ""), run.task}].push_back(read_run(run));
  }

  nlohmann::json results = {{"experiment", e.name}, {"scale", scale}, {"runs_planned", runs.size()},
                            {"runs_complete", runs.size() - missing.size()}, {"missing", missing},
                            {"statistics", {{"bootstrap_resamples", kResamples}, {"bootstrap_seed", kSeed},
                                            {"confidence", 0.95}, {"table1_last_episodes", kLastEpisodes},
                                            {"table1_ddof", kDdof}, {"final", "the mean return of the last evaluation"}}}};
  std::string final_md = "| configuration | task | seeds | final online, mean [95% CI] | final target, mean [95% CI] | "
                         "drops online | drops target |\n|---|---|---|---|---|---|---|\n";
  std::string final_csv = "configuration,task,seeds,final_online,final_online_low,final_online_high,final_target,"
                          "final_target_low,final_target_high,drops_online,drops_target\n";
  std::string table1_md = "| configuration | task | seeds | max per-seed std, last 100 training episodes (ours) | the paper's | "
                          "mean per-seed std [95% t interval] |\n|---|---|---|---|---|---|\n";
  std::string table1_csv = "configuration,task,seeds,max_std,paper,mean_std,mean_std_low,mean_std_high\n";
  nlohmann::json per_group = nlohmann::json::array();
  std::map<std::string, std::map<std::string, std::vector<double>>> finals;  // config -> task -> target-or-online finals
  for (const auto& [key, seeds] : groups) {
    const auto& [config, task] = key;
    const double threshold = e.thresholds.at(task);
    std::vector<double> final_on, final_tg;
    rl::stats::Groups train;
    int drops_on = 0, drops_tg = 0;
    nlohmann::json seed_list = nlohmann::json::array();
    for (const auto& s : seeds) {
      final_on.push_back(s.online.empty() ? std::nan("") : s.online.back());
      final_tg.push_back(s.target.empty() ? std::nan("") : s.target.back());
      train.push_back(s.training_returns.empty() ? std::vector<double>{0.0} : s.training_returns);
      const int d_on = s.online.empty() ? 0 : rl::stats::count_drops_after_reaching(s.online, threshold);
      const bool has_target = !s.target.empty() && std::isfinite(s.target.back());
      const int d_tg = has_target ? rl::stats::count_drops_after_reaching(s.target, threshold) : 0;
      drops_on += d_on;
      drops_tg += d_tg;
      seed_list.push_back({{"seed", s.seed}, {"final_online", final_on.back()}, {"final_target", has_target ? nlohmann::json(final_tg.back()) : nlohmann::json()},
                           {"best_online", s.online.empty() ? 0.0 : *std::max_element(s.online.begin(), s.online.end())},
                           {"std_last_training_episodes", rl::stats::per_seed_std(train.back(), kLastEpisodes, kDdof)},
                           {"drops_online", d_on}, {"drops_target", d_tg}, {"diverged", s.diverged}});
    }
    const auto on_ci = rl::stats::bootstrap_mean(final_on, 0.95, kResamples, kSeed);
    const bool targets = std::all_of(final_tg.begin(), final_tg.end(), [](double v) { return std::isfinite(v); });
    const auto tg_ci = targets ? rl::stats::bootstrap_mean(final_tg, 0.95, kResamples, kSeed) : rl::stats::Interval{};
    const double max_std = rl::stats::max_over_seeds(train, kLastEpisodes, kDdof);
    const auto std_ci = rl::stats::per_seed_std_interval(train, kLastEpisodes, kDdof, 0.95);
    const double paper = e.paper_table1.count(config) && e.paper_table1.at(config).count(task)
                             ? e.paper_table1.at(config).at(task) : std::nan("");
    finals[config][task] = targets && config.find("ctd3") == 0 ? final_tg : final_on;
    per_group.push_back({{"configuration", config}, {"task", task}, {"threshold", threshold}, {"seeds", seed_list},
                         {"final_online", interval_json(on_ci)},
                         {"final_target", targets ? interval_json(tg_ci) : nlohmann::json()},
                         {"table1_max_std", max_std}, {"table1_paper", std::isfinite(paper) ? nlohmann::json(paper) : nlohmann::json()},
                         {"mean_std", interval_json(std_ci)}, {"drops_online", drops_on}, {"drops_target", drops_tg}});
    final_md += fmt::format("| {} | {} | {} | {} [{}, {}] | {} | {} | {} |\n", config, task, seeds.size(), fixed(on_ci.estimate),
                            fixed(on_ci.low), fixed(on_ci.high),
                            targets ? fmt::format("{} [{}, {}]", fixed(tg_ci.estimate), fixed(tg_ci.low), fixed(tg_ci.high)) : "-",
                            drops_on, targets ? std::to_string(drops_tg) : "-");
    final_csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", config, task, seeds.size(), on_ci.estimate, on_ci.low,
                             on_ci.high, targets ? fmt::format("{}", tg_ci.estimate) : "", targets ? fmt::format("{}", tg_ci.low) : "",
                             targets ? fmt::format("{}", tg_ci.high) : "", drops_on, targets ? std::to_string(drops_tg) : "");
    table1_md += fmt::format("| {} | {} | {} | {} | {} | {} [{}, {}] |\n", config, task, seeds.size(), fixed(max_std, 2),
                             std::isfinite(paper) ? fixed(paper, 0) : "-", fixed(std_ci.estimate, 2), fixed(std_ci.low, 2),
                             fixed(std_ci.high, 2));
    table1_csv += fmt::format("{},{},{},{},{},{},{},{}\n", config, task, seeds.size(), max_std,
                              std::isfinite(paper) ? fmt::format("{}", paper) : "", std_ci.estimate, std_ci.low, std_ci.high);
    // The curves: step, then each seed's online and target means.
    std::string curve = "step";
    for (const auto& s : seeds) curve += fmt::format(",online_seed{0},target_seed{0}", s.seed);
    curve += "\n";
    std::size_t longest = 0;
    for (const auto& s : seeds) longest = std::max(longest, s.steps.size());
    for (std::size_t i = 0; i < longest; ++i) {
      std::int64_t step = 0;  // the step of row i in the longest run
      for (const auto& s : seeds)
        if (i < s.steps.size()) step = s.steps[i];
      curve.append(std::to_string(step));
      for (const auto& s : seeds)
        curve += i < s.steps.size() ? fmt::format(",{},{}", s.online[i], std::isfinite(s.target[i]) ? fmt::format("{}", s.target[i]) : "")
                                    : std::string(",,");
      curve += "\n";
    }
    fs::create_directories(out / "curves");
    rl::write_file_atomic(out / "curves" / fmt::format("{}_{}.csv", config, task), curve);
  }
  results["groups"] = per_group;

  // The probability that Conservative TD3 (its target actor) ends above TD3 (its online actor),
  // per task and over the tasks that have both, with a stratified bootstrap interval.
  if (finals.count("ctd3") && finals.count("td3")) {
    rl::stats::Groups x, y;
    nlohmann::json per_task = nlohmann::json::object();
    for (const auto& task : e.tasks)
      if (finals["ctd3"].count(task) && finals["td3"].count(task)) {
        x.push_back(finals["ctd3"][task]);
        y.push_back(finals["td3"][task]);
        per_task[task] = rl::stats::probability_of_improvement({x.back()}, {y.back()});
      }
    if (!x.empty()) {
      results["probability_of_improvement"] = {
          {"what", "P(final of C-TD3's target actor > final of TD3's online actor), averaged over tasks"},
          {"per_task", per_task},
          {"overall", interval_json(rl::stats::probability_of_improvement_interval(x, y, 0.95, kResamples, kSeed))}};
    }
  }

  rl::write_file_atomic(out / "results.json", results.dump(1) + "\n");
  rl::write_file_atomic(out / "final.md", final_md);
  rl::write_file_atomic(out / "final.csv", final_csv);
  rl::write_file_atomic(out / "table1.md", table1_md);
  rl::write_file_atomic(out / "table1.csv", table1_csv);
  fmt::print("collected {} of {} runs of {} at scale {} into {}\n", runs.size() - missing.size(), runs.size(), e.name,
             scale, out.string());
  if (!missing.empty()) fmt::print("missing ({}): {}{}\n", missing.size(), missing[0].get<std::string>(),
                                   missing.size() > 1 ? fmt::format(" and {} more (see results.json)", missing.size() - 1) : "");
  return 0;
}

}  // namespace ch10
