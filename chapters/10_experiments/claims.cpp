// The claims of the paper's Section 5.3, each judged per task by the probability of improvement
// (10.3) and its stratified bootstrap interval (10.2): "reproduced" when the interval excludes 0.5
// on the claimed side, "opposite" when it excludes 0.5 on the other, "not shown" otherwise.
#include "10_experiments/claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "random/rng.hpp"
#include "stats/robust.hpp"

namespace ch10 {
namespace {

using rl::stats::Interval;

struct Verdict {
  Interval p;        // P(X > Y) with its interval
  std::string word;  // reproduced, not shown, opposite
};

// The claim says P(X > Y) > 0.5 (`higher`) or < 0.5 (not `higher`).
Verdict judge(const std::vector<double>& x, const std::vector<double>& y, bool higher) {
  const Interval p = rl::stats::probability_of_improvement_interval({x}, {y}, kConfidence, kResamples, kBootstrapSeed);
  const bool above = p.low > 0.5, below = p.high < 0.5;
  return {p, (higher ? above : below) ? "reproduced" : (higher ? below : above) ? "opposite" : "not shown"};
}

std::string interval_text(const Interval& i, int digits = 2) {
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", i.estimate, digits, i.low, digits, i.high, digits);
}


std::vector<SeedFacts> without_failed(const std::vector<SeedFacts>& seeds) {
  std::vector<SeedFacts> kept;
  for (const auto& s : seeds)
    if (!s.failed) kept.push_back(s);
  return kept;
}

int failed_count(const std::vector<SeedFacts>& seeds) {
  return static_cast<int>(std::count_if(seeds.begin(), seeds.end(), [](const SeedFacts& s) { return s.failed; }));
}

double final_of(const SeedFacts& s) { return s.reported.empty() ? std::nan("") : s.reported.back(); }

template <class F>
std::vector<double> each(const std::vector<SeedFacts>& seeds, F f) {
  std::vector<double> out;
  for (const auto& s : seeds) out.push_back(f(s));
  return out;
}

// The index of the first evaluation at or above tau; -1 if none.
std::ptrdiff_t first_reaching(const std::vector<double>& m, double tau) {
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i] >= tau) return static_cast<std::ptrdiff_t>(i);
  return -1;
}

// A comparison of one statistic on each task: X's and Y's seeds, all and without failed seeds.
struct Comparison {
  std::string statistic;  // e.g. "P(sigma of C-TD3 < sigma of TD3)"
  std::function<std::vector<double>(const std::vector<SeedFacts>&, const std::string& task)>
      values;  // higher: the claim's side
  bool higher = true;
};

struct TaskRow {
  std::string task, word, word_without_failed;
  nlohmann::json json;
  std::string cells;  // the markdown cells after the task
};

// `planned`: the seeds a verdict needs on each side (the scale's seeds).
std::string incomplete(std::size_t nx, std::size_t ny, std::size_t planned) {
  return fmt::format("incomplete ({} and {} of {} seeds)", nx, ny, planned);
}

TaskRow compare_on_task(const Comparison& c, const std::string& task, const std::vector<SeedFacts>& x,
                        const std::vector<SeedFacts>& y, std::size_t planned) {
  TaskRow row;
  row.task = task;
  Verdict all = judge(c.values(x, task), c.values(y, task), c.higher);
  if (x.size() < planned || y.size() < planned) all.word = incomplete(x.size(), y.size(), planned);
  row.word = all.word;
  const auto x_ok = without_failed(x), y_ok = without_failed(y);
  row.word_without_failed = "(no failed seed)";
  nlohmann::json ok = nullptr;
  if (failed_count(x) + failed_count(y) > 0) {
    if (x_ok.empty() || y_ok.empty()) {
      row.word_without_failed = "(every seed of one side failed)";
    } else {
      const Verdict v = judge(c.values(x_ok, task), c.values(y_ok, task), c.higher);
      row.word_without_failed = fmt::format("{} {}", interval_text(v.p), v.word);
      ok = {{"p", interval_json(v.p)}, {"verdict", v.word}};
    }
  }
  row.json = {{"task", task}, {"seeds_x", x.size()}, {"seeds_y", y.size()}, {"failed_x", failed_count(x)},
              {"failed_y", failed_count(y)}, {"p", interval_json(all.p)}, {"verdict", all.word},
              {"without_failed", ok}};
  row.cells = fmt::format("{} / {} | {} | {} | {}", x.size(), y.size(), interval_text(all.p), all.word,
                          row.word_without_failed);
  return row;
}

const std::vector<SeedFacts>* find(const Facts& f, const std::string& label, const std::string& task) {
  if (!f.count(label) || !f.at(label).count(task) || f.at(label).at(task).empty()) return nullptr;
  return &f.at(label).at(task);
}

std::string variant_of(const Experiment& e, const std::string& configuration) {
  for (const auto& c : e.configurations)
    if (c.name == configuration) return c.variant;
  return "";
}

// One claim judged on several tasks: a table, and the count of tasks it is reproduced on.
struct ClaimTable {
  int reproduced = 0, judged = 0, incomplete = 0;
  std::string markdown;
  nlohmann::json per_task = nlohmann::json::array();
};

ClaimTable claim_table(const Comparison& c, const std::vector<std::string>& tasks, const Facts& f, const std::string& x,
                       const std::string& y, std::size_t planned,
                       const std::function<std::string(const std::string&, const std::vector<SeedFacts>&,
                                                       const std::vector<SeedFacts>&)>& summary) {
  ClaimTable t;
  t.markdown = fmt::format(
      "| task | seeds C-TD3 / TD3 | what the seeds show | {} [95% CI] | verdict | without failed seeds |\n"
      "|---|---|---|---|---|---|\n",
      c.statistic);
  for (const auto& task : tasks) {
    const auto* xs = find(f, x, task);
    const auto* ys = find(f, y, task);
    if (!xs || !ys) continue;
    TaskRow row = compare_on_task(c, task, *xs, *ys, planned);
    const std::string shows = summary(task, *xs, *ys);
    row.json["shows"] = shows;
    ++t.judged;
    if (row.word == "reproduced") ++t.reproduced;
    if (row.word.rfind("incomplete", 0) == 0) ++t.incomplete;
    t.per_task.push_back(row.json);
    const auto bar = row.cells.find(" | ");
    t.markdown.append(
        fmt::format("| {} | {} | {} | {} |\n", task, row.cells.substr(0, bar), shows, row.cells.substr(bar + 3)));
  }
  return t;
}

std::string mean_text(const std::vector<double>& v, int digits = 1) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? "-" : fmt::format("{:.{}f}", s / static_cast<double>(v.size()), digits);
}

}  // namespace

nlohmann::json interval_json(const rl::stats::Interval& i) {
  return {{"estimate", i.estimate}, {"low", i.low}, {"high", i.high}};
}

ClaimsReport judge_claims(const Experiment& e, const Facts& f, std::size_t planned_seeds) {
  ClaimsReport r;
  auto threshold = [&](const std::string& task) {
    return e.thresholds.count(task) ? e.thresholds.at(task) : std::nan("");
  };
  auto drops = [&](const std::vector<SeedFacts>& seeds, const std::string& task) {
    return each(seeds, [&](const SeedFacts& s) {
      return static_cast<double>(
          s.reported.empty() ? 0 : rl::stats::count_drops_after_reaching(s.reported, threshold(task)));
    });
  };
  auto reached = [&](const std::vector<SeedFacts>& seeds, const std::string& task) {
    return static_cast<int>(std::count_if(seeds.begin(), seeds.end(), [&](const SeedFacts& s) {
      return first_reaching(s.reported, threshold(task)) >= 0;
    }));
  };
  auto finals = [](const std::vector<SeedFacts>& seeds, const std::string&) { return each(seeds, final_of); };
  std::string md;

  if (e.name == "figure3") {
    const std::string x = variant_of(e, "ctd3"), y = variant_of(e, "td3");
    // The baseline check: our TD3's mean final score against the published TD3 at the same steps.
    md.append(
        "## The baseline check: our TD3 against the published TD3\n\n"
        "| task | our steps | our TD3, mean final [95% CI] | published TD3 (steps) | ours / published | verdict |\n"
        "|---|---|---|---|---|---|\n");
    nlohmann::json baseline = nlohmann::json::array();
    for (const auto& task : e.tasks) {
      const auto* ys = find(f, y, task);
      if (!ys || !e.published_td3.count(task)) continue;
      const auto pub = e.published_td3.at(task);
      const auto v = each(*ys, final_of);
      const Interval ci = rl::stats::bootstrap_mean(v, kConfidence, kResamples, kBootstrapSeed);
      const std::int64_t steps = ys->front().total_timesteps;
      std::string word = steps != pub.steps ? fmt::format("needs {} steps", pub.steps)
                         : ci.estimate >= 0.5 * pub.mean ? "sound" : "below half: a bug to find";
      if (ys->size() < planned_seeds) word += fmt::format(" (so far: {} of {} seeds)", ys->size(), planned_seeds);
      baseline.push_back({{"task", task},
                          {"steps", steps},
                          {"final", interval_json(ci)},
                          {"published_steps", pub.steps},
                          {"published_mean", pub.mean},
                          {"verdict", word}});
      md.append(fmt::format("| {} | {} | {} | {:.0f} ({}) | {} | {} |\n", task, steps, interval_text(ci, 1), pub.mean,
                            pub.steps, steps == pub.steps ? fmt::format("{:.2f}", ci.estimate / pub.mean) : "-", word));
    }
    r.json["baseline"] = baseline;

    auto section = [&](const std::string& key, const std::string& title, const Comparison& c,
                       const std::vector<std::string>& tasks, int needed, const auto& summary) {
      ClaimTable t = claim_table(c, tasks, f, x, y, planned_seeds, summary);
      const bool yes = t.judged == static_cast<int>(tasks.size()) && t.reproduced >= needed;
      std::string word = yes ? "reproduced" : "not reproduced";
      if (!yes && (t.incomplete > 0 || t.judged < static_cast<int>(tasks.size()))) word = "incomplete";
      md.append(fmt::format("\n## {}\n\n{}\n**{}**: reproduced on {} of {} tasks; the rule needs {}.\n", title,
                            t.markdown, word, t.reproduced, t.judged, needed));
      r.json[key] = {{"claim", title},           {"statistic", c.statistic},
                     {"per_task", t.per_task},   {"tasks_reproduced", t.reproduced},
                     {"tasks_judged", t.judged}, {"tasks_needed", needed},
                     {"verdict", word}};
    };
    auto neg = [](std::vector<double> v) {
      for (double& a : v) a = -a;
      return v;
    };

    // Claim 1: the variance of individual seeds (10.4) is lower on every task.
    section("claim1", "Claim 1: C-TD3 reduces the variance of individual seeds, on all six tasks",
            {"P(sigma C-TD3 < sigma TD3)", [&](const std::vector<SeedFacts>& s, const std::string&) {
               return neg(each(s, [](const SeedFacts& k) { return k.sigma; }));
             }, true},
            e.tasks, static_cast<int>(e.tasks.size()),
            [](const std::string&, const std::vector<SeedFacts>& a, const std::vector<SeedFacts>& b) {
              return fmt::format("mean sigma {} / {}", mean_text(each(a, [](const SeedFacts& k) { return k.sigma; })),
                                 mean_text(each(b, [](const SeedFacts& k) { return k.sigma; })));
            });

    // Claim 2: fewer drops (10.6) on most tasks (at least four of six).
    section("claim2", "Claim 2: C-TD3 is more stable on most tasks (fewer drops below the threshold)",
            {"P(drops C-TD3 < drops TD3)",
             [&](const std::vector<SeedFacts>& s, const std::string& task) { return neg(drops(s, task)); }, true},
            e.tasks, static_cast<int>(e.tasks.size()) / 2 + 1,
            [&](const std::string& task, const std::vector<SeedFacts>& a, const std::vector<SeedFacts>& b) {
              const auto da = drops(a, task), db = drops(b, task);
              return fmt::format("reached {}: {} / {} seeds; drops {:.0f} / {:.0f}", threshold(task), reached(a, task),
                                 reached(b, task), rl::stats::mean(da) * static_cast<double>(da.size()),
                                 rl::stats::mean(db) * static_cast<double>(db.size()));
            });

    // Claim 3: on the two pendulums, the drop rate after first reaching the threshold is lower
    // (over the seeds that reached it and have later evaluations).
    {
      const std::vector<std::string> pendulums = {"InvertedPendulum", "InvertedDoublePendulum"};
      md.append(
          "\n## Claim 3: on the pendulums, an optimal policy once found is kept (a lower drop rate)\n\n"
          "| task | seeds that reached the threshold, C-TD3 / TD3 | drop rate (drops / later evaluations), C-TD3 / TD3 "
          "| "
          "P(rate C-TD3 < rate TD3) [95% CI] | verdict |\n|---|---|---|---|---|\n");
      nlohmann::json per_task = nlohmann::json::array();
      int reproduced = 0, judged = 0;
      for (const auto& task : pendulums) {
        const auto* xs = find(f, x, task);
        const auto* ys = find(f, y, task);
        if (!xs || !ys) continue;
        ++judged;
        auto rates = [&](const std::vector<SeedFacts>& seeds, int& later_total, int& drops_total) {
          std::vector<double> out;
          later_total = drops_total = 0;
          for (const auto& s : seeds) {
            const auto i = first_reaching(s.reported, threshold(task));
            const int later = i < 0 ? 0 : static_cast<int>(s.reported.size()) - static_cast<int>(i) - 1;
            if (later <= 0) continue;
            const int d = rl::stats::count_drops_after_reaching(s.reported, threshold(task));
            later_total += later;
            drops_total += d;
            out.push_back(-static_cast<double>(d) / later);  // higher: the claim's side
          }
          return out;
        };
        int lx = 0, dx = 0, ly = 0, dy = 0;
        const auto rx = rates(*xs, lx, dx), ry = rates(*ys, ly, dy);
        std::string word = "cannot tell (fewer than two seeds reached the threshold)";
        std::string p_text = "-";
        nlohmann::json p = nullptr;
        if (rx.size() >= 2 && ry.size() >= 2) {
          const Verdict v = judge(rx, ry, true);
          word = v.word;
          p_text = interval_text(v.p);
          p = interval_json(v.p);
        }
        if (xs->size() < planned_seeds || ys->size() < planned_seeds)
          word = incomplete(xs->size(), ys->size(), planned_seeds);
        if (word == "reproduced") ++reproduced;
        per_task.push_back({{"task", task}, {"seeds_reached_x", rx.size()}, {"seeds_reached_y", ry.size()},
                            {"drops_x", dx}, {"later_evaluations_x", lx}, {"drops_y", dy}, {"later_evaluations_y", ly},
                            {"p", p}, {"verdict", word}});
        md.append(fmt::format("| {} | {} / {} | {}/{} / {}/{} | {} | {} |\n", task, rx.size(), ry.size(), dx, lx, dy,
                              ly, p_text, word));
      }
      std::string word = judged == 2 && reproduced == 2 ? "reproduced" : "not reproduced";
      if (word != "reproduced" && judged < 2) word = "incomplete";
      for (const auto& t : per_task)
        if (word != "reproduced" && t["verdict"].get<std::string>().rfind("incomplete", 0) == 0) word = "incomplete";
      md.append(
          fmt::format("\n**{}**: reproduced on {} of {} tasks; the rule needs both.\n", word, reproduced, judged));
      r.json["claim3"] = {{"per_task", per_task}, {"tasks_reproduced", reproduced}, {"verdict", word}};
    }

    // Claim 4: on Walker2d, a C-TD3 seed gets stuck: it did not fail, ends below half of the best
    // seed's final score, and made no swap in the last third of its run.
    if (const auto* xs = find(f, x, "Walker2d")) {
      double best = -INFINITY;
      for (const auto& s : *xs) best = std::max(best, final_of(s));
      md.append("\n## Claim 4: on Walker2d, some C-TD3 seeds get stuck sub-optimally\n\n"
                "| seed | failed | final target score | last swap (step) | stuck |\n|---|---|---|---|---|\n");
      nlohmann::json seeds = nlohmann::json::array();
      int stuck = 0;
      for (const auto& s : *xs) {
        const bool late_swap = s.last_swap >= s.total_timesteps - s.total_timesteps / 3;
        const bool is_stuck = !s.failed && final_of(s) < 0.5 * best && !late_swap;
        stuck += is_stuck;
        seeds.push_back({{"seed", s.seed},
                         {"failed", s.failed},
                         {"final", final_of(s)},
                         {"last_swap", s.last_swap},
                         {"stuck", is_stuck}});
        md.append(fmt::format("| {} | {} | {:.1f} | {} | {} |\n", s.seed, s.failed ? "yes" : "no", final_of(s),
                              s.last_swap < 0 ? "none" : std::to_string(s.last_swap), is_stuck ? "yes" : "no"));
      }
      const std::string word = stuck > 0 ? "reproduced"
                               : xs->size() < planned_seeds
                                   ? fmt::format("incomplete ({} of {} seeds)", xs->size(), planned_seeds)
                                   : "not shown";
      md.append(fmt::format("\n**{}**: {} stuck seed(s); the best seed ends at {:.1f}, half of it is {:.1f}.\n", word,
                            stuck, best, 0.5 * best));
      r.json["claim4"] = {{"seeds", seeds}, {"best_final", best}, {"stuck", stuck}, {"verdict", word}};
    }

    // Claim 5a: on Ant, C-TD3 ends below TD3.
    section("claim5a", "Claim 5a: on Ant, C-TD3 is sub-optimal (a lower final score)",
            {"P(final C-TD3 > final TD3)", finals, false}, {"Ant"}, 1,
            [&](const std::string&, const std::vector<SeedFacts>& a, const std::vector<SeedFacts>& b) {
              return fmt::format("mean final {} / {}", mean_text(each(a, final_of)), mean_text(each(b, final_of)));
            });
  } else if (e.name == "figure4" && !e.configurations.empty()) {
    // Claim 5b: on Ant, C-TD3 at a lower confidence ends above C-TD3 at the default 0.9.
    const std::string x = e.configurations.front().variant, y = "figure3/ctd3";
    const auto* xs = find(f, x, "Ant");
    const auto* ys = find(f, y, "Ant");
    if (xs && ys) {
      const Comparison c{"P(final at 0.2 > final at 0.9)", finals, true};
      const TaskRow row = compare_on_task(c, "Ant", *xs, *ys, planned_seeds);
      const std::string shows =
          fmt::format("mean final target {} / {}", mean_text(each(*xs, final_of)), mean_text(each(*ys, final_of)));
      md.append(fmt::format(
          "## Claim 5b: on Ant, a lower confidence helps C-TD3\n\n"
          "| task | seeds {} / figure3's ctd3 | what the seeds show | {} [95% CI] | verdict | without failed seeds |\n"
          "|---|---|---|---|---|---|\n| Ant | {} |\n\n**{}**\n",
          x, c.statistic,
          [&] {
            const auto bar = row.cells.find(" | ");
            return row.cells.substr(0, bar) + " | " + shows + " | " + row.cells.substr(bar + 3);
          }(),
          row.word));
      r.json["claim5b"] = row.json;
      r.json["claim5b"]["shows"] = shows;
    }
  }
  if (!md.empty())
    r.markdown =
        "# " + e.name +
        ": the paper's claims, judged by the rules of chapter 10\n\n"
        "C-TD3 stands for its target actor, TD3 for its online actor. P is the probability of improvement (10.3) "
        "with its 95% stratified bootstrap interval (10.2); a verdict is *reproduced* when the interval excludes 0.5 "
        "on the claimed side, *opposite* when it excludes 0.5 on the other, *not shown* otherwise.\n\n" +
        md;
  return r;
}

std::string power_table(int seeds, int trials, std::uint64_t seed) {
  rl::Rng rng = rl::Rng::stream(seed, "power");
  std::string md = fmt::format(
      "| shift d (standard deviations) | true P(X > Y) | one task: reproduced | one task: opposite | "
      "all six tasks reproduced | at least four of six |\n|---|---|---|---|---|---|\n");
  for (const double d : {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0}) {
    int yes = 0, opposite = 0;
    for (int t = 0; t < trials; ++t) {
      std::vector<double> x(seeds), y(seeds);
      for (auto& v : x) v = rng.normal(d, 1.0);
      for (auto& v : y) v = rng.normal(0.0, 1.0);
      const Verdict v = judge(x, y, true);
      yes += v.word == "reproduced";
      opposite += v.word == "opposite";
    }
    const double p = static_cast<double>(yes) / trials;
    double four = 0;  // binomial: at least 4 of 6 independent tasks
    for (int k = 4; k <= 6; ++k)
      four +=
          std::tgamma(7.0) / (std::tgamma(k + 1.0) * std::tgamma(7.0 - k)) * std::pow(p, k) * std::pow(1 - p, 6 - k);
    md.append(fmt::format("| {:.1f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", d, 0.5 * std::erfc(-d / 2.0),
                          p, static_cast<double>(opposite) / trials, std::pow(p, 6), four));
  }
  return md;
}

}  // namespace ch10
