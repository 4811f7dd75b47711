// Experiment files (TOML, read with toml++) and the plan of runs they describe.
#include "10_experiments/experiment.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/process.hpp"
#include "tasks/task_list.hpp"

namespace ch10 {
namespace fs = std::filesystem;
namespace {

// Reading one file: every error names the file and the key.
class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw rl::UsageError(fmt::format("{}: {}: {}", file_.string(), where, problem));
  }
  // Refuses keys other than `allowed` (a typo must not pass silently).
  void only(const toml::table& t, const std::string& where, const std::set<std::string>& allowed) const {
    for (const auto& [key, value] : t)
      if (!allowed.count(std::string(key.str())))
        fail(where.empty() ? std::string(key.str()) : where + "." + std::string(key.str()),
             fmt::format("unknown key; allowed: {}", fmt::join(allowed, ", ")));
  }
  const toml::table& table(const toml::node* n, const std::string& where) const {
    if (!n || !n->is_table()) fail(where, "missing or not a table");
    return *n->as_table();
  }
  std::string text(const toml::node* n, const std::string& where, bool required = true) const {
    if (!n) {
      if (required) fail(where, "missing; a string is needed");
      return "";
    }
    if (!n->is_string()) fail(where, "not a string");
    return std::string(*n->value<std::string_view>());
  }
  std::vector<std::string> texts(const toml::node* n, const std::string& where) const {
    std::vector<std::string> out;
    if (!n) return out;
    if (!n->is_array()) fail(where, "not an array of strings");
    for (const auto& item : *n->as_array()) out.push_back(text(&item, where));
    return out;
  }
  // A setting's value as command-line text: numbers as written, lists joined by commas.
  std::string value_text(const toml::node& n, const std::string& where) const {
    if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
    if (n.is_floating_point()) return fmt::format("{}", *n.value<double>());
    if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
    if (n.is_string()) return std::string(*n.value<std::string_view>());
    if (n.is_array()) {
      std::string joined;
      for (const auto& item : *n.as_array()) {
        if (item.is_array() || item.is_table()) fail(where, "a list of lists or tables is not a setting");
        if (!joined.empty()) joined.append(",");
        joined.append(value_text(item, where));
      }
      return joined;
    }
    fail(where, "not a number, a string, a boolean or a list of them");
  }
  Settings settings(const toml::node* n, const std::string& where) const {
    Settings out;
    if (!n) return out;
    for (const auto& [key, value] : table(n, where)) {
      const std::string k(key.str());
      if (k == "task" || k == "seed" || k == "total_timesteps" || k == "out")
        fail(where + "." + k, "set by the experiment itself (tasks, seeds, total_timesteps); not a setting here");
      out.emplace_back(k, value_text(value, where + "." + k));
    }
    return out;
  }

 private:
  fs::path file_;
};

// a < b's values: later sources replace a key in place, new keys are appended.
void merge(Settings& into, const Settings& from) {
  for (const auto& [key, value] : from) {
    auto it = std::find_if(into.begin(), into.end(), [&k = key](const auto& kv) { return kv.first == k; });
    if (it == into.end()) into.emplace_back(key, value);
    else it->second = value;
  }
}

// `s` as a shell word: unquoted when it is made of safe characters only.
std::string shell_word(const std::string& s) {
  const bool safe = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("_./,=:+-").find(c) != std::string_view::npos;
  });
  return safe ? s : rl::shell_quote(s);
}

std::string flag(const std::string& key) {
  std::string f = "--" + key;
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

}  // namespace

std::string Run::command() const {
  std::string line = executable;
  for (const auto& a : args) line.append(" ").append(shell_word(a));
  return line;
}

fs::path experiments_dir() {
  if (const char* dir = std::getenv("RL_EXPERIMENTS"); dir && *dir) return dir;
  return fs::path(RL_SOURCE_DIR) / "chapters" / "10_experiments" / "experiments";
}

std::vector<std::string> experiment_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(experiments_dir(), ec))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

Experiment load_experiment(const std::string& name) {
  const auto names = experiment_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw rl::UsageError(fmt::format("unknown experiment '{}'; allowed: {} (files in {})", name, fmt::join(names, ", "),
                                     experiments_dir().string()));
  return load_experiment_file(experiments_dir() / (name + ".toml"));
}

double Experiment::failure_level(const std::string& task) const {
  if (!failure_random_mean.count(task)) return -std::numeric_limits<double>::infinity();
  return failure_random_mean.at(task) + failure_sigmas * failure_random_std.at(task);
}

std::string read_ascii_toml(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw rl::UsageError(fmt::format("{}: not a file", file.string()));
  const std::string text = rl::read_file(file);
  // toml++ 3.3 (Debian 12) reaches __builtin_unreachable on some non-ASCII characters outside
  // strings (found by tests/fuzz/fuzz_experiment): such a byte never reaches it.
  int line = 1, column = 1;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) >= 0x80)
      throw rl::UsageError(
          fmt::format("{}:{}:{}: a non-ASCII character; allowed: ASCII only", file.string(), line, column));
    if (c == '\n') ++line, column = 1;
    else ++column;
  }
  return text;
}

Experiment load_experiment_file(const fs::path& file) {
  const Reader r(file);
  toml::table doc;
  try {
    doc = toml::parse(read_ascii_toml(file), file.string());
  } catch (const toml::parse_error& e) {
    throw rl::UsageError(
        fmt::format("{}:{}: not valid TOML: {}", file.string(), e.source().begin.line, e.description()));
  }
  r.only(doc, "",
         {"title", "paper", "uses", "tasks", "configuration", "grid", "thresholds", "paper_table1", "normalization",
          "failure", "published_td3", "scales"});
  Experiment e;
  e.name = file.stem().string();
  e.title = r.text(doc.get("title"), "title");
  e.paper = r.text(doc.get("paper"), "paper");
  e.uses = r.texts(doc.get("uses"), "uses");
  e.tasks = r.texts(doc.get("tasks"), "tasks");
  if (e.tasks.empty()) r.fail("tasks", "missing or empty; a list of task names is needed");
  const auto& known = rl::task_names();
  for (const auto& t : e.tasks)
    if (std::find(known.begin(), known.end(), t) == known.end())
      r.fail("tasks", fmt::format("unknown task '{}'; allowed: {}", t, fmt::join(known, ", ")));

  const toml::array* configs = doc.get("configuration") ? doc.get("configuration")->as_array() : nullptr;
  if (!configs || configs->empty()) r.fail("configuration", "missing; at least one [[configuration]] is needed");
  for (std::size_t i = 0; i < configs->size(); ++i) {
    const std::string where = fmt::format("configuration[{}]", i);
    const auto& t = r.table(configs->get(i), where);
    r.only(t, where, {"name", "executable", "algorithm", "variant", "settings"});
    Configuration c{r.text(t.get("name"), where + ".name"), r.text(t.get("executable"), where + ".executable"),
                    r.text(t.get("algorithm"), where + ".algorithm"), r.text(t.get("variant"), where + ".variant"),
                    r.settings(t.get("settings"), where + ".settings")};
    static const std::set<std::string> executables = {"ch06_ddpg", "ch07_td3", "ch09_conservative_td3"};
    if (!executables.count(c.executable))
      r.fail(where + ".executable", fmt::format("'{}'; allowed: {}", c.executable, fmt::join(executables, ", ")));
    for (const auto& other : e.configurations)
      if (other.name == c.name) r.fail(where + ".name", "'" + c.name + "' is used twice");
    e.configurations.push_back(std::move(c));
  }

  if (const toml::node* g = doc.get("grid")) {
    if (!g->is_array()) r.fail("grid", "not an array of tables ([[grid]])");
    for (std::size_t i = 0; i < g->as_array()->size(); ++i) {
      const std::string where = fmt::format("grid[{}]", i);
      const auto& t = r.table(g->as_array()->get(i), where);
      r.only(t, where, {"setting", "short", "values"});
      GridAxis axis{r.text(t.get("setting"), where + ".setting"), r.text(t.get("short"), where + ".short"), {}};
      const toml::node* values = t.get("values");
      if (!values || !values->is_array() || values->as_array()->empty())
        r.fail(where + ".values", "missing or empty; a list of values is needed");
      for (const auto& v : *values->as_array()) axis.values.push_back(r.value_text(v, where + ".values"));
      e.grid.push_back(std::move(axis));
    }
  }

  if (const toml::node* th = doc.get("thresholds"))
    for (const auto& [key, value] : r.table(th, "thresholds")) {
      if (!value.is_number()) r.fail("thresholds." + std::string(key.str()), "not a number");
      e.thresholds[std::string(key.str())] = *value.value<double>();
    }
  for (const auto& t : e.tasks)
    if (!e.thresholds.count(t)) r.fail("thresholds", "no threshold for task " + t + "; every task needs one");
  if (const toml::node* paper = doc.get("paper_table1"))
    for (const auto& [config, values] : r.table(paper, "paper_table1"))
      for (const auto& [task, value] : r.table(&values, "paper_table1." + std::string(config.str()))) {
        if (!value.is_number())
          r.fail("paper_table1." + std::string(config.str()) + "." + std::string(task.str()), "not a number");
        e.paper_table1[std::string(config.str())][std::string(task.str())] = *value.value<double>();
      }

  if (const toml::node* norm = doc.get("normalization")) {
    r.only(r.table(norm, "normalization"), "normalization", {"random", "reference"});
    for (const char* which : {"random", "reference"}) {
      auto& into = std::string(which) == "random" ? e.normalization_random : e.normalization_reference;
      const std::string where = std::string("normalization.") + which;
      for (const auto& t : e.tasks) {
        const toml::node* v = r.table(norm->as_table()->get(which), where).get(t);
        if (!v || !v->is_number()) r.fail(where, "no number for task " + t + "; every task needs one");
        into[t] = *v->value<double>();
      }
    }
  }

  if (const toml::node* f = doc.get("failure")) {
    const auto& t = r.table(f, "failure");
    r.only(t, "failure", {"sigmas", "random_mean", "random_std"});
    const toml::node* sigmas = t.get("sigmas");
    if (!sigmas || !sigmas->is_number() || *sigmas->value<double>() < 0)
      r.fail("failure.sigmas", "missing or not a number >= 0");
    e.failure_sigmas = *sigmas->value<double>();
    for (const char* which : {"random_mean", "random_std"}) {
      auto& into = std::string(which) == "random_mean" ? e.failure_random_mean : e.failure_random_std;
      const std::string where = std::string("failure.") + which;
      for (const auto& task : e.tasks) {
        const toml::node* v = r.table(t.get(which), where).get(task);
        if (!v || !v->is_number()) r.fail(where, "no number for task " + task + "; every task needs one");
        into[task] = *v->value<double>();
      }
    }
  }
  if (const toml::node* p = doc.get("published_td3"))
    for (const auto& [task, value] : r.table(p, "published_td3")) {
      const std::string where = "published_td3." + std::string(task.str());
      if (std::find(e.tasks.begin(), e.tasks.end(), std::string(task.str())) == e.tasks.end())
        r.fail(where, "not a task of this experiment");
      const auto& entry = r.table(&value, where);
      r.only(entry, where, {"steps", "mean"});
      const toml::node* steps = entry.get("steps");
      const toml::node* mean = entry.get("mean");
      if (!steps || !steps->is_integer() || *steps->value<std::int64_t>() <= 0)
        r.fail(where + ".steps", "missing or not an integer > 0");
      if (!mean || !mean->is_number()) r.fail(where + ".mean", "missing or not a number");
      e.published_td3[std::string(task.str())] = {*steps->value<std::int64_t>(), *mean->value<double>()};
    }

  const auto& scales = r.table(doc.get("scales"), "scales");
  for (const auto& [key, node] : scales) {
    const std::string name(key.str()), where = "scales." + name;
    const auto& allowed = scale_names();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      r.fail(where, fmt::format("unknown scale; allowed: {}", fmt::join(allowed, ", ")));
    const auto& t = r.table(&node, where);
    r.only(t, where, {"seeds", "total_timesteps", "settings", "configuration", "grid"});
    Scale s;
    const toml::node* seeds = t.get("seeds");
    if (!seeds || !seeds->is_array() || seeds->as_array()->empty()) r.fail(where + ".seeds", "missing or empty");
    for (const auto& v : *seeds->as_array()) {
      if (!v.is_integer() || *v.value<std::int64_t>() < 0) r.fail(where + ".seeds", "not a whole number >= 0");
      s.seeds.push_back(static_cast<std::uint64_t>(*v.value<std::int64_t>()));
    }
    const toml::node* steps = t.get("total_timesteps");
    auto positive = [&](const toml::node& v, const std::string& w) {
      if (!v.is_integer() || *v.value<std::int64_t>() < 1) r.fail(w, "not a whole number >= 1");
      return *v.value<std::int64_t>();
    };
    if (!steps) r.fail(where + ".total_timesteps", "missing");
    if (steps->is_table()) {
      for (const auto& task : e.tasks) {
        const toml::node* v = steps->as_table()->get(task);
        if (!v) r.fail(where + ".total_timesteps", "no length for task " + task);
        s.total_timesteps[task] = positive(*v, where + ".total_timesteps." + task);
      }
    } else {
      for (const auto& task : e.tasks) s.total_timesteps[task] = positive(*steps, where + ".total_timesteps");
    }
    s.settings = r.settings(t.get("settings"), where + ".settings");
    if (const toml::node* per = t.get("configuration"))
      for (const auto& [cname, cnode] : r.table(per, where + ".configuration")) {
        const std::string w = where + ".configuration." + std::string(cname.str());
        if (std::none_of(e.configurations.begin(), e.configurations.end(),
                         [&n = cname](const Configuration& c) { return c.name == n.str(); }))
          r.fail(w, "no configuration of that name");
        r.only(r.table(&cnode, w), w, {"settings"});
        s.configuration_settings[std::string(cname.str())] =
            r.settings(cnode.as_table()->get("settings"), w + ".settings");
      }
    if (const toml::node* grid = t.get("grid"))
      for (const auto& [setting, values] : r.table(grid, where + ".grid")) {
        const std::string w = where + ".grid." + std::string(setting.str());
        auto axis = std::find_if(e.grid.begin(), e.grid.end(),
                                 [&s = setting](const GridAxis& a) { return a.setting == s.str(); });
        if (axis == e.grid.end()) r.fail(w, "not a setting of the [[grid]]");
        if (!values.is_array() || values.as_array()->size() != axis->values.size())
          r.fail(w, fmt::format("needs a list of {} values, one for each of the grid's", axis->values.size()));
        for (const auto& v : *values.as_array()) s.grid[std::string(setting.str())].push_back(r.value_text(v, w));
      }
    e.scales[name] = std::move(s);
  }
  if (e.scales.empty()) r.fail("scales", "no scale; allowed: smoke, here, paper");
  return e;
}

std::vector<Run> plan(const Experiment& e, const std::string& scale, const fs::path& root) {
  const auto& names = scale_names();
  if (std::find(names.begin(), names.end(), scale) == names.end())
    throw rl::UsageError(fmt::format("--scale {}: unknown scale; allowed: {}", scale, fmt::join(names, ", ")));
  const auto found = e.scales.find(scale);
  if (found == e.scales.end())
    throw rl::UsageError(
        fmt::format("experiment {} has no scale {} (its file has no [scales.{}])", e.name, scale, scale));
  const Scale& s = found->second;
  // A grid of many axes multiplies fast: refuse a sweep no machine would run before building it.
  constexpr std::size_t kMaxRuns = 100000;
  std::size_t count = s.seeds.size() * e.configurations.size() * e.tasks.size();
  for (const auto& axis : e.grid) {
    const std::size_t n = s.grid.count(axis.setting) ? s.grid.at(axis.setting).size() : axis.values.size();
    count = n == 0 || count <= kMaxRuns / n ? count * n : kMaxRuns + 1;
  }
  if (count > kMaxRuns)
    throw rl::UsageError(fmt::format("experiment {} at scale {}: more than {} runs; allowed: at most {} (fewer seeds, "
                                     "tasks or grid values)", e.name, scale, kMaxRuns, kMaxRuns));

  // The grid's points: every combination, the last axis varying fastest.
  std::vector<Settings> points(1);
  for (const auto& axis : e.grid) {
    const auto& values = s.grid.count(axis.setting) ? s.grid.at(axis.setting) : axis.values;
    std::vector<Settings> next;
    for (const auto& p : points)
      for (std::size_t i = 0; i < values.size(); ++i) {
        Settings q = p;
        q.emplace_back(axis.setting, values[i]);
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }

  std::vector<Run> runs;
  for (const std::uint64_t seed : s.seeds)
    for (const auto& c : e.configurations)
      for (const auto& task : e.tasks)
        for (std::size_t p = 0; p < points.size(); ++p) {
          Run run;
          run.configuration = c.name;
          run.task = task;
          run.executable = c.executable;
          run.seed = seed;
          run.total_timesteps = s.total_timesteps.at(task);
          // The grid point's own labels use the file's values, so that a smoke variant has the
          // same folder name as its full-scale twin.
          run.variant = c.variant;
          for (std::size_t a = 0; a < e.grid.size(); ++a) {
            std::size_t stride = 1;
            for (std::size_t b = a + 1; b < e.grid.size(); ++b) stride *= e.grid[b].values.size();
            run.variant += "-" + e.grid[a].short_name + e.grid[a].values[(p / stride) % e.grid[a].values.size()];
          }
          run.settings = c.settings;
          merge(run.settings, s.settings);
          if (s.configuration_settings.count(c.name)) merge(run.settings, s.configuration_settings.at(c.name));
          merge(run.settings, points[p]);
          run.dir = root / e.name / scale / c.algorithm / task / run.variant / ("seed" + std::to_string(seed));
          run.args = {
              "--task", task, "--seed", std::to_string(seed), "--total-timesteps", std::to_string(run.total_timesteps)};
          for (const auto& [key, value] : run.settings) {
            if (value == "true" || value == "false") {  // a switch: --name or --no-name
              run.args.push_back(value == "true" ? flag(key) : "--no-" + flag(key).substr(2));
            } else {
              run.args.push_back(flag(key));
              run.args.push_back(value);
            }
          }
          run.args.push_back("--out");
          run.args.push_back(run.dir.string());
          run.args.push_back("--quiet");
          runs.push_back(std::move(run));
        }
  return runs;
}

}  // namespace ch10
