// Reading runs and reducing them to the experiment's numbers.
#include "10_experiments/collect.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "10_experiments/claims.hpp"
#include "10_experiments/runner.hpp"
#include "io/atomic_file.hpp"
#include "io/process.hpp"
#include "stats/robust.hpp"

namespace ch10 {
namespace fs = std::filesystem;
namespace {

constexpr std::uint64_t kSeed = kBootstrapSeed;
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
  bool failed = false;                        // (10.9): the best online evaluation never above the failure level
  std::int64_t last_swap = -1;                // swaps.csv: the step of the last swap (-1: none or no file)
  std::int64_t total_timesteps = 0;
};

SeedResult read_run(const Run& run, double failure_level) {
  SeedResult r;
  r.seed = run.seed;
  r.total_timesteps = run.total_timesteps;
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
  r.failed = r.online.empty() || *std::max_element(r.online.begin(), r.online.end()) <= failure_level;
  if (fs::exists(run.dir / "swaps.csv"))
    for (const auto& row : read_csv(run.dir / "swaps.csv"))
      if (row.at("swap") == "1") r.last_swap = std::stoll(row.at("step"));
  return r;
}

std::string fixed(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-"; }

// One (configuration, variant, task) of the experiment or of one it uses: its complete seeds.
struct Group {
  std::string label;  // the variant, "figure3/ctd3" for a used experiment's
  std::string configuration, task;
  std::vector<SeedResult> seeds;
  std::vector<fs::path> dirs;
};

std::string file_label(std::string label) {
  std::replace(label.begin(), label.end(), '/', '_');
  return label;
}

// The curves of a group: step, the means over seeds, then each seed's online and target means.
std::string curve_csv(const Group& g) {
  std::string curve = "step,mean_online,mean_target";
  for (const auto& s : g.seeds) curve.append(fmt::format(",online_seed{0},target_seed{0}", s.seed));
  curve.append("\n");
  std::size_t longest = 0;
  for (const auto& s : g.seeds) longest = std::max(longest, s.steps.size());
  for (std::size_t i = 0; i < longest; ++i) {
    std::int64_t step = 0;
    double on = 0, tg = 0;
    int n_on = 0, n_tg = 0;
    std::string cells;
    for (const auto& s : g.seeds) {
      if (i >= s.steps.size()) {
        cells.append(",,");
        continue;
      }
      step = s.steps[i];
      on += s.online[i];
      ++n_on;
      cells.append(fmt::format(",{}", s.online[i]));
      if (std::isfinite(s.target[i])) {
        tg += s.target[i];
        ++n_tg;
        cells.append(fmt::format(",{}", s.target[i]));
      } else {
        cells.append(",");
      }
    }
    curve.append(fmt::format("{},{},{}{}\n", step, on / n_on, n_tg ? fmt::format("{}", tg / n_tg) : "", cells));
  }
  return curve;
}

// Runs gnuplot on figures/SCRIPT with the variables given; a missing gnuplot is a note, not an error.
void plot(const std::string& script, const std::vector<std::pair<std::string, std::string>>& vars,
          const fs::path& png) {
  std::string e;
  for (const auto& [k, v] : vars) e.append(fmt::format("{}='{}'; ", k, v));
  e.append(fmt::format("png='{}'", png.string()));
  const fs::path source = fs::path(RL_SOURCE_DIR);
  const rl::CommandOutput r = rl::run_command(
      fmt::format("cd {} && gnuplot -e {} figures/{}", rl::shell_quote(source.string()), rl::shell_quote(e), script));
  if (r.status != 0) {  // gnuplot's message: its last non-empty line says what went wrong
    std::istringstream in(r.text);
    std::string line, why;
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t^") != std::string::npos) why = line;
    fmt::print("note: {} was not drawn (gnuplot: {})\n", png.string(), why);
  }
}

}  // namespace

int collect(const Experiment& e, const std::string& scale, const fs::path& root) {
  const fs::path sweep = sweep_dir(root, e.name, scale);
  const fs::path out = fs::absolute(sweep / "results");
  fs::create_directories(out / "curves");
  const auto runs = plan(e, scale, root);

  // The groups, in plan order: this experiment's, then those of the experiments it uses (on its tasks).
  std::vector<Group> groups;
  nlohmann::json missing = nlohmann::json::array();
  std::size_t complete = 0;  // of this experiment's own runs
  auto add = [&](const Run& run, const std::string& label) {
    if (!fs::exists(run.dir / "summary.json")) {
      missing.push_back(fs::relative(run.dir, root).generic_string());
      return;
    }
    if (label == run.variant) ++complete;
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const Group& x) { return x.label == label && x.task == run.task; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{label, run.configuration, run.task, {}, {}});
    g->seeds.push_back(read_run(run, e.failure_level(run.task)));
    g->dirs.push_back(run.dir);
  };
  for (const auto& run : runs) add(run, run.variant);
  for (const auto& use : e.uses) {  // "figure3" or "figure3:ctd3" (one configuration of it)
    const std::string used = use.substr(0, use.find(':'));
    const std::string only = use.find(':') == std::string::npos ? "" : use.substr(use.find(':') + 1);
    const fs::path used_sweep = sweep_dir(root, used, scale);
    Experiment u = fs::exists(used_sweep / "experiment.toml") ? load_experiment_file(used_sweep / "experiment.toml")
                                                              : load_experiment(used);
    u.name = used;
    for (const auto& run : plan(u, scale, root))
      if (std::find(e.tasks.begin(), e.tasks.end(), run.task) != e.tasks.end() &&
          (only.empty() || run.configuration == only))
        add(run, used + "/" + run.variant);
  }

  nlohmann::json results = {{"experiment", e.name},
                            {"scale", scale},
                            {"runs_planned", runs.size()},
                            {"runs_complete", complete},
                            {"missing", missing},
                            {"statistics",
                             {{"bootstrap_resamples", kResamples},
                              {"bootstrap_seed", kSeed},
                              {"confidence", kConfidence},
                              {"table1_last_episodes", kLastEpisodes},
                              {"table1_ddof", kDdof},
                              {"final", "the mean return of the last evaluation"}}}};
  std::string final_md =
      "| variant | task | seeds | failed (10.9) | final online, mean [95% CI] | final target, mean [95% CI] | "
      "drops online | drops target |\n|---|---|---|---|---|---|---|---|\n";
  std::string final_csv = "variant,task,seeds,failed,final_online,final_online_low,final_online_high,final_target,"
                          "final_target_low,final_target_high,drops_online,drops_target\n";
  std::string table1_md =
      "| variant | task | seeds | max per-seed std, last 100 training episodes (ours) | the paper's | "
      "mean per-seed std [95% t interval] |\n|---|---|---|---|---|---|\n";
  std::string table1_csv = "variant,task,seeds,max_std,paper,mean_std,mean_std_low,mean_std_high\n";
  nlohmann::json per_group = nlohmann::json::array();
  // configuration -> task -> the finals of the actor it stands for; all seeds, and without failed seeds
  std::map<std::string, std::map<std::string, std::vector<double>>> finals, finals_ok;
  Facts facts;  // for the claims: every seed
  // One group's rows: over all its seeds, or (`without_failed`) over those that did not fail.
  auto summarize = [&](const Group& g, bool without_failed) {
    const std::string label = without_failed ? g.label + " (without failed)" : g.label;
    const double threshold = e.thresholds.count(g.task) ? e.thresholds.at(g.task) : std::nan("");
    std::vector<double> final_on, final_tg;
    rl::stats::Groups train;
    int drops_on = 0, drops_tg = 0, failed = 0;
    std::string failed_seeds;
    nlohmann::json seed_list = nlohmann::json::array();
    for (const auto& s : g.seeds) {
      final_on.push_back(s.online.empty() ? std::nan("") : s.online.back());
      final_tg.push_back(s.target.empty() ? std::nan("") : s.target.back());
      train.push_back(s.training_returns.empty() ? std::vector<double>{0.0} : s.training_returns);
      const int d_on = s.online.empty() ? 0 : rl::stats::count_drops_after_reaching(s.online, threshold);
      const bool has_target = !s.target.empty() && std::isfinite(s.target.back());
      const int d_tg = has_target ? rl::stats::count_drops_after_reaching(s.target, threshold) : 0;
      drops_on += d_on;
      drops_tg += d_tg;
      if (s.failed) failed_seeds.append(failed_seeds.empty() ? "" : " ").append(std::to_string(s.seed));
      failed += s.failed;
      seed_list.push_back(
          {{"seed", s.seed},
           {"final_online", final_on.back()},
           {"final_target", has_target ? nlohmann::json(final_tg.back()) : nlohmann::json()},
           {"best_online", s.online.empty() ? 0.0 : *std::max_element(s.online.begin(), s.online.end())},
           {"std_last_training_episodes", rl::stats::per_seed_std(train.back(), kLastEpisodes, kDdof)},
           {"drops_online", d_on},
           {"drops_target", d_tg},
           {"diverged", s.diverged},
           {"failed", s.failed},
           {"last_swap", s.last_swap >= 0 ? nlohmann::json(s.last_swap) : nlohmann::json()}});
    }
    const auto on_ci = rl::stats::bootstrap_mean(final_on, kConfidence, kResamples, kSeed);
    const bool targets = std::all_of(final_tg.begin(), final_tg.end(), [](double v) { return std::isfinite(v); });
    const auto tg_ci =
        targets ? rl::stats::bootstrap_mean(final_tg, kConfidence, kResamples, kSeed) : rl::stats::Interval{};
    const double max_std = rl::stats::max_over_seeds(train, kLastEpisodes, kDdof);
    const auto std_ci = rl::stats::per_seed_std_interval(train, kLastEpisodes, kDdof, kConfidence);
    const bool own = g.label.find('/') == std::string::npos;
    const double paper =
        own && e.paper_table1.count(g.configuration) && e.paper_table1.at(g.configuration).count(g.task)
            ? e.paper_table1.at(g.configuration).at(g.task)
            : std::nan("");
    // The actor each algorithm stands for: Conservative TD3's target (the one it trusts), TD3's online.
    const bool reports_target = targets && g.configuration.rfind("ctd3", 0) == 0;
    if (own) (without_failed ? finals_ok : finals)[g.configuration][g.task] = reports_target ? final_tg : final_on;
    if (!without_failed)
      for (std::size_t k = 0; k < g.seeds.size(); ++k) {
        const auto& s = g.seeds[k];
        facts[g.label][g.task].push_back(SeedFacts{s.seed, reports_target ? s.target : s.online,
                                                   rl::stats::per_seed_std(train[k], kLastEpisodes, kDdof), s.failed,
                                                   s.last_swap, s.total_timesteps});
      }
    per_group.push_back({{"variant", g.label},
                         {"configuration", g.configuration},
                         {"task", g.task},
                         {"seeds_included", without_failed ? "without failed" : "all"},
                         {"threshold", threshold},
                         {"failure_level", e.failure_level(g.task)},
                         {"failed", failed},
                         {"seeds", seed_list},
                         {"final_online", interval_json(on_ci)},
                         {"final_target", targets ? interval_json(tg_ci) : nlohmann::json()},
                         {"table1_max_std", max_std},
                         {"table1_paper", std::isfinite(paper) ? nlohmann::json(paper) : nlohmann::json()},
                         {"mean_std", interval_json(std_ci)},
                         {"drops_online", drops_on},
                         {"drops_target", drops_tg}});
    final_md.append(fmt::format(
        "| {} | {} | {} | {} | {} [{}, {}] | {} | {} | {} |\n", label, g.task, g.seeds.size(),
        failed ? fmt::format("{} (seed {})", failed, failed_seeds) : "0", fixed(on_ci.estimate), fixed(on_ci.low),
        fixed(on_ci.high),
        targets ? fmt::format("{} [{}, {}]", fixed(tg_ci.estimate), fixed(tg_ci.low), fixed(tg_ci.high)) : "-",
        drops_on, targets ? std::to_string(drops_tg) : "-"));
    final_csv.append(fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{}\n", label, g.task, g.seeds.size(), failed, on_ci.estimate, on_ci.low,
        on_ci.high, targets ? fmt::format("{}", tg_ci.estimate) : "", targets ? fmt::format("{}", tg_ci.low) : "",
        targets ? fmt::format("{}", tg_ci.high) : "", drops_on, targets ? std::to_string(drops_tg) : ""));
    table1_md.append(fmt::format("| {} | {} | {} | {} | {} | {} [{}, {}] |\n", label, g.task, g.seeds.size(),
                                 fixed(max_std, 2), std::isfinite(paper) ? fixed(paper, 0) : "-",
                                 fixed(std_ci.estimate, 2), fixed(std_ci.low, 2), fixed(std_ci.high, 2)));
    table1_csv.append(fmt::format("{},{},{},{},{},{},{},{}\n", label, g.task, g.seeds.size(), max_std,
                                  std::isfinite(paper) ? fmt::format("{}", paper) : "", std_ci.estimate, std_ci.low,
                                  std_ci.high));
  };
  for (const auto& g : groups) {
    summarize(g, false);
    Group ok{g.label, g.configuration, g.task, {}, {}};
    for (std::size_t k = 0; k < g.seeds.size(); ++k)
      if (!g.seeds[k].failed) {
        ok.seeds.push_back(g.seeds[k]);
        ok.dirs.push_back(g.dirs[k]);
      }
    if (!ok.seeds.empty() && ok.seeds.size() < g.seeds.size()) summarize(ok, true);
    rl::write_file_atomic(out / "curves" / fmt::format("{}_{}.csv", file_label(g.label), g.task), curve_csv(g));
    // The failed seeds (10.9), for the figures to mark: "seed3 seed5", written only if one failed.
    std::string failed_names;
    for (const auto& s : g.seeds)
      if (s.failed) failed_names.append(failed_names.empty() ? "" : " ").append(fmt::format("seed{}", s.seed));
    if (!failed_names.empty())
      rl::write_file_atomic(out / "curves" / fmt::format("{}_{}_failed.txt", file_label(g.label), g.task),
                            failed_names + "\n");
    // The swap tests of Conservative TD3 (Figure 4a-c): step, seed, each actor's std, the difference of the means.
    if (fs::exists(g.dirs.front() / "swaps.csv")) {
      std::string swaps = "step,seed,std_online,std_target,mean_difference\n";
      for (std::size_t k = 0; k < g.dirs.size(); ++k)
        for (const auto& row : read_csv(g.dirs[k] / "swaps.csv"))
          swaps.append(fmt::format("{},{},{},{},{}\n", row.at("step"), g.seeds[k].seed, row.at("std_online"),
                                   row.at("std_target"),
                                   std::stod(row.at("mean_online")) - std::stod(row.at("mean_target"))));
      rl::write_file_atomic(out / "curves" / fmt::format("swaps_{}_{}.csv", file_label(g.label), g.task), swaps);
    }
  }
  results["groups"] = per_group;

  // The probability that Conservative TD3 (its target actor) ends above TD3 (its online actor),
  // per task and over the tasks that have both, with a stratified bootstrap interval; over all
  // seeds, and without the failed ones (a task where one side has none left is left out).
  auto improvement = [&](std::map<std::string, std::map<std::string, std::vector<double>>>& f) -> nlohmann::json {
    if (!finals.count("ctd3") || !finals.count("td3")) return nullptr;
    rl::stats::Groups x, y;
    nlohmann::json per_task = nlohmann::json::object();
    for (const auto& task : e.tasks) {
      const auto* xs =
          f["ctd3"].count(task) ? &f["ctd3"][task] : (finals["ctd3"].count(task) ? &finals["ctd3"][task] : nullptr);
      const auto* ys =
          f["td3"].count(task) ? &f["td3"][task] : (finals["td3"].count(task) ? &finals["td3"][task] : nullptr);
      if (!xs || !ys) continue;
      x.push_back(*xs);
      y.push_back(*ys);
      per_task[task] = rl::stats::probability_of_improvement({x.back()}, {y.back()});
    }
    if (x.empty()) return nullptr;
    return {{"what", "P(final of C-TD3's target actor > final of TD3's online actor), averaged over tasks"},
            {"per_task", per_task},
            {"overall",
             interval_json(rl::stats::probability_of_improvement_interval(x, y, kConfidence, kResamples, kSeed))}};
  };
  if (auto p = improvement(finals); !p.is_null()) results["probability_of_improvement"] = p;
  // Without failed seeds: a task with no failed seed keeps all of its seeds.
  if (!finals_ok.empty())
    if (auto p = improvement(finals_ok); !p.is_null()) results["probability_of_improvement_without_failed"] = p;

  // The paper's claims (Section 5.3), judged by the rules fixed before the runs were collected.
  const ClaimsReport claims = judge_claims(e, facts, e.scales.at(scale).seeds.size());
  if (!claims.markdown.empty()) {
    results["claims"] = claims.json;
    rl::write_file_atomic(out / "claims.md", claims.markdown);
  }

  // Across tasks (eqs. (10.1), (10.7)): each run's final score normalised per task (0: the random
  // policy, 1: the published TD3 at 1M steps), the interquartile mean of all runs with a stratified
  // bootstrap interval, and the performance profile: the fraction of runs above each tau.
  std::string aggregate_md;
  if (!e.normalization_reference.empty()) {
    std::vector<double> taus;
    for (int k = 0; k <= 30; ++k) taus.push_back(0.05 * k);
    std::string profile_csv = "tau";
    std::vector<std::vector<double>> profiles;
    nlohmann::json aggregate = nlohmann::json::object();
    aggregate_md =
        "| configuration | tasks | runs | IQM of normalised finals [95% stratified bootstrap CI] | mean [95% CI] |\n"
        "|---|---|---|---|---|\n";
    // All seeds, then (where some failed) without the failed seeds: a task with none failed keeps all.
    std::vector<std::pair<std::string, std::map<std::string, std::map<std::string, std::vector<double>>>>> views = {
        {"", finals}};
    if (!finals_ok.empty()) {
      auto merged = finals;
      for (const auto& [config, per_task] : finals_ok)
        for (const auto& [task, v] : per_task) merged[config][task] = v;
      views.emplace_back(" (without failed)", merged);
    }
    for (const auto& [suffix, view] : views)
    for (const auto& [config_name, per_task] : view) {
      const std::string config = config_name + suffix;
      rl::stats::Groups normalized;
      std::vector<double> all;
      for (const auto& task : e.tasks) {
        if (!per_task.count(task)) continue;
        normalized.push_back(rl::stats::normalize(per_task.at(task), e.normalization_random.at(task),
                                                  e.normalization_reference.at(task)));
        all.insert(all.end(), normalized.back().begin(), normalized.back().end());
      }
      if (normalized.empty()) continue;
      const auto iqm = rl::stats::stratified_bootstrap(normalized, rl::stats::pooled_interquartile_mean, kConfidence,
                                                       kResamples, kSeed);
      const auto mean = rl::stats::stratified_bootstrap(
          normalized, [](const rl::stats::Groups& g) {
            std::vector<double> pooled;
            for (const auto& x : g) pooled.insert(pooled.end(), x.begin(), x.end());
            return rl::stats::mean(pooled);
          },
          kConfidence, kResamples, kSeed);
      profiles.push_back(rl::stats::performance_profile(all, taus));
      profile_csv.append(",").append(config);
      aggregate[config] = {{"tasks", normalized.size()}, {"runs", all.size()}, {"iqm", interval_json(iqm)},
                           {"mean", interval_json(mean)}, {"performance_profile", profiles.back()}};
      aggregate_md.append(fmt::format("| {} | {} | {} | {:.3f} [{:.3f}, {:.3f}] | {:.3f} [{:.3f}, {:.3f}] |\n", config,
                                      normalized.size(), all.size(), iqm.estimate, iqm.low, iqm.high, mean.estimate,
                                      mean.low, mean.high));
    }
    profile_csv.append("\n");
    for (std::size_t k = 0; k < taus.size(); ++k) {
      profile_csv.append(fmt::format("{}", taus[k]));
      for (const auto& p : profiles) profile_csv.append(fmt::format(",{}", p[k]));
      profile_csv.append("\n");
    }
    results["aggregate"] = {
        {"normalization", "(final - random policy mean) / (published TD3 at 1M - random policy mean), per task"},
        {"taus", taus},
        {"configurations", aggregate}};
    rl::write_file_atomic(out / "aggregate.md", aggregate_md);
    rl::write_file_atomic(out / "curves" / "performance_profile.csv", profile_csv);
  }

  rl::write_file_atomic(out / "results.json", results.dump(1) + "\n");
  rl::write_file_atomic(out / "final.md", final_md);
  rl::write_file_atomic(out / "final.csv", final_csv);
  rl::write_file_atomic(out / "table1.md", table1_md);
  rl::write_file_atomic(out / "table1.csv", table1_csv);

  // The figures (PNG bytes depend on cairo and the fonts; the numbers above do not).
  std::vector<std::string> label_list;
  for (const auto& g : groups)
    if (std::find(label_list.begin(), label_list.end(), file_label(g.label)) == label_list.end())
      label_list.push_back(file_label(g.label));
  const std::string tasks = fmt::format("{}", fmt::join(e.tasks, " ")),
                    labels = fmt::format("{}", fmt::join(label_list, " "));
  const std::string curves = (out / "curves").string();
  if (e.name == "ablation") {
    // Figures 6-11: one per (evaluation frequency, episodes), the four confidences in each.
    for (const auto& f : e.grid.at(0).values)
      for (const auto& n : e.grid.at(1).values) {
        std::string these;
        for (const auto& c : e.grid.at(2).values)
          these.append(these.empty() ? "" : " ").append(fmt::format("ctd3-f{}-n{}-c{}", f, n, c));
        plot("ch10_curves.gp",
             {{"curves", curves},
              {"tasks", tasks},
              {"labels", these},
              {"actors", "target"},
              {"heading", fmt::format("Conservative TD3 on Hopper, a test every {} steps on {} episodes", f, n)}},
             out / fmt::format("ablation_f{}_n{}.png", f, n));
      }
  } else if (e.name == "figure4") {
    plot("ch10_figure4.gp", {{"curves", curves}, {"labels", labels}}, out / "figure4.png");
  } else {
    plot("ch10_curves.gp", {{"curves", curves}, {"tasks", tasks}, {"labels", labels}, {"actors", "reported"},
                            {"heading", e.title}}, out / (e.name + ".png"));
    if (!e.normalization_reference.empty())
      plot("ch10_profile.gp", {{"curves", curves}}, out / "performance_profile.png");
    if (e.name == "figure3")
      plot("ch10_curves.gp",
           {{"curves", curves},
            {"tasks", tasks},
            {"labels", labels},
            {"actors", "online target"},
            {"heading", "Figure 12: the online and the target actor (means over seeds)"},
            {"means_only", "1"}},
           out / "figure12.png");
  }

  fmt::print("collected {} of {} runs of {} at scale {} into {}\n", complete, runs.size(), e.name, scale,
             (sweep / "results").string());
  if (!missing.empty())
    fmt::print("missing ({}): {}{}\n", missing.size(), missing[0].get<std::string>(),
               missing.size() > 1 ? fmt::format(" and {} more (see results.json)", missing.size() - 1) : "");
  return 0;
}

}  // namespace ch10
