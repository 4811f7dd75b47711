// Running plans: process spawning, signal forwarding, the bookkeeping files, status.
#include "10_experiments/runner.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/build_info.hpp"
#include "io/checkpoint_folder.hpp"
#include "tasks/mujoco_task.hpp"

namespace ch10 {
namespace fs = std::filesystem;
namespace {

// ---- Signals: a stop request is recorded and passed on to every child at once (kill(2) is safe
// inside a handler). No SA_RESTART, so that waitpid returns and the pool notices.
constexpr int kMaxChildren = 256;
volatile std::sig_atomic_t g_stop = 0;
volatile pid_t g_children[kMaxChildren] = {};

extern "C" void forward_signal(int sig) {
  g_stop = sig;
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] > 0) ::kill(g_children[i], sig);
}

class ForwardSignals {
 public:
  ForwardSignals() {
    struct sigaction a {};
    a.sa_handler = forward_signal;
    sigemptyset(&a.sa_mask);
    sigaction(SIGTERM, &a, &old_term_);
    sigaction(SIGINT, &a, &old_int_);
  }
  ~ForwardSignals() {
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGINT, &old_int_, nullptr);
  }
  ForwardSignals(const ForwardSignals&) = delete;
  ForwardSignals& operator=(const ForwardSignals&) = delete;

 private:
  struct sigaction old_term_ {}, old_int_ {};
};

void track(pid_t pid) {
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] == 0) {
      g_children[i] = pid;
      return;
    }
  throw std::logic_error("ch10: too many children");
}
void untrack(pid_t pid) {
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] == pid) g_children[i] = 0;
}

std::string host_name() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", std::gmtime(&t));
  return text;
}

// The exit code of a waitpid status: the code, or 128 + the signal that ended it.
int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// The args a run needs now: resume a folder that holds a run, else start it.
std::vector<std::string> args_now(const Run& run) {
  if (fs::exists(run.dir / "config.toml")) return {"--out", run.dir.string(), "--resume", "--quiet"};
  return run.args;
}

// This process's environment, with $RL_TASK_MODELS pointing to the sweep's frozen task models (freeze) where the
// sweep has them; a sweep frozen before they were copied reads the build's.
std::vector<std::string> child_environment(const fs::path& root) {
  const fs::path models = fs::absolute(root / "bin" / "tasks");
  const bool frozen = fs::is_directory(models);
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e)
    if (!frozen || std::strncmp(*e, "RL_TASK_MODELS=", 15) != 0) env.emplace_back(*e);
  if (frozen) env.push_back("RL_TASK_MODELS=" + models.string());
  return env;
}

// Starts `run` with its output appended to its log; returns the child's pid.
pid_t spawn(const Run& run, const fs::path& root, const fs::path& sweep) {
  const fs::path exe = root / "bin" / run.executable;
  const auto args = args_now(run);
  fs::create_directories(sweep / "logs");
  const fs::path log = log_file(sweep, run, ".log");
  {
    std::ofstream out(log, std::ios::app);
    std::string line = exe.string();
    for (const auto& a : args) line += " " + a;
    out << "== " << now_text() << " UTC on " << host_name() << ": " << line << "\n";
  }
  std::vector<std::string> argv_text = {exe.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text = child_environment(root);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  const int fd = ::open(log.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw rl::IoError("cannot open " + log.string() + ": " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw rl::IoError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(fd);
  track(pid);
  rl::write_file_atomic(log_file(sweep, run, ".running"), fmt::format("{} {}\n", host_name(), pid));
  return pid;
}

void finished(const Run& run, const fs::path& sweep, pid_t pid, int code) {
  untrack(pid);
  rl::write_file_atomic(log_file(sweep, run, ".exit"), fmt::format("{}\n", code));
  fs::remove(log_file(sweep, run, ".running"));
}

// Waits for any child; -1 when a signal interrupted the wait.
pid_t wait_any(int& status) {
  const pid_t pid = ::waitpid(-1, &status, 0);
  if (pid < 0 && errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  return pid;
}

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

nlohmann::json to_json(const Run& r) {
  return {{"configuration", r.configuration}, {"task", r.task},     {"variant", r.variant},
          {"executable", r.executable},       {"seed", r.seed},     {"total_timesteps", r.total_timesteps},
          {"dir", r.dir.string()},            {"args", r.args}};
}

}  // namespace

fs::path sweep_dir(const fs::path& root, const std::string& experiment, const std::string& scale) {
  return root / experiment / scale;
}

fs::path log_file(const fs::path& sweep, const Run& run, const std::string& ext) {
  // <algorithm>_<task>_<variant>_seed<k>: the run folder's path below the sweep, flattened.
  std::string name = fs::relative(run.dir, sweep).generic_string();
  std::replace(name.begin(), name.end(), '/', '_');
  return sweep / "logs" / (name + ext);
}

void freeze(const std::vector<Run>& runs, const fs::path& root, const fs::path& sweep, const fs::path& bin) {
  fs::create_directories(root / "bin");
  std::vector<std::string> exes = {"ch10_experiments"};
  for (const auto& r : runs)
    if (std::find(exes.begin(), exes.end(), r.executable) == exes.end()) exes.push_back(r.executable);
  for (const auto& exe : exes) {
    const fs::path to = root / "bin" / exe;
    if (fs::exists(to)) continue;  // frozen at the first run: a rebuild cannot change a sweep midway
    if (!fs::exists(bin / exe))
      throw rl::UsageError(fmt::format("{} is not built in {}; build it first (cmake --build --preset release)", exe,
                                       bin.string()));
    const fs::path tmp = to.string() + ".tmp";
    fs::copy_file(bin / exe, tmp, fs::copy_options::overwrite_existing);
    fs::rename(tmp, to);
  }
  // The task models too, for the same reason, and so that a sweep runs where the source tree is not.
  if (const fs::path models = root / "bin" / "tasks"; !fs::exists(models)) {
    const fs::path from = rl::task_model_dir();
    if (!fs::is_directory(from))
      throw rl::UsageError(fmt::format("the task models' folder {} does not exist; allowed: a folder with the tasks' "
                                       "MJCF files ($RL_TASK_MODELS, or common/tasks of the source tree)",
                                       from.string()));
    const fs::path tmp = models.string() + ".tmp";
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    for (const auto& file : fs::directory_iterator(from))
      if (file.path().extension() == ".xml") fs::copy_file(file.path(), tmp / file.path().filename());
    fs::rename(tmp, models);
  }
  const std::string revision = rl::build_info().value("git_revision", "unknown");
  if (!fs::exists(root / "bin" / "REVISION")) {
    rl::write_file_atomic(root / "bin" / "REVISION", revision + "\n");
  } else if (const std::string frozen = rl::read_file(root / "bin" / "REVISION"); frozen != revision + "\n") {
    fmt::print("note: the runs use the binaries frozen in {} at revision {}, not this build ({}); for this build's "
               "binaries use another --out\n", (root / "bin").string(), frozen.substr(0, frozen.find('\n')), revision);
  }

  nlohmann::json plan = nlohmann::json::array();
  std::string tsv;
  for (const auto& r : runs) {
    plan.push_back(to_json(r));
    tsv += r.dir.string() + "\t" + r.command() + "\n";
  }
  fs::create_directories(sweep);
  const fs::path file = sweep / "plan.json";
  if (fs::exists(file)) {
    if (nlohmann::json::parse(rl::read_file(file)) != plan)
      throw rl::UsageError(fmt::format("{} holds another plan of this experiment (the experiment file or the scale "
                                       "changed since its first run); choose another --out, or delete it",
                                       file.string()));
    return;
  }
  rl::write_file_atomic(sweep / "plan.tsv", tsv);
  rl::write_file_atomic(file, plan.dump(1) + "\n");
}

std::vector<Run> read_frozen_plan(const fs::path& sweep) {
  const fs::path file = sweep / "plan.json";
  if (!fs::exists(file)) throw rl::UsageError(file.string() + " does not exist: start the sweep with `run` first");
  std::vector<Run> runs;
  try {
    for (const auto& j : nlohmann::json::parse(rl::read_file(file))) {
      Run r;
      r.configuration = j.at("configuration");
      r.task = j.at("task");
      r.variant = j.at("variant");
      r.executable = j.at("executable");
      r.seed = j.at("seed");
      r.total_timesteps = j.at("total_timesteps");
      r.dir = j.at("dir").get<std::string>();
      r.args = j.at("args").get<std::vector<std::string>>();
      runs.push_back(std::move(r));
    }
  } catch (const nlohmann::json::exception& e) {
    throw rl::UsageError(
        fmt::format("{}: not a plan written by ch10_experiments ({}) (a corrupt file)", file.string(), e.what()));
  }
  return runs;
}

int exec_one(const Run& run, const fs::path& root, const fs::path& sweep, bool verbose) {
  if (fs::exists(run.dir / "summary.json")) {
    if (verbose) fmt::print("{}: complete\n", run.dir.string());
    return rl::kExitFinished;
  }
  const ForwardSignals forward;
  g_stop = 0;
  const pid_t pid = spawn(run, root, sweep);
  int status = 0;
  while (true) {
    const pid_t done = wait_any(status);
    if (done == pid) break;
  }
  const int code = exit_code(status);
  finished(run, sweep, pid, code);
  if (verbose) fmt::print("{}: exit {} ({})\n", run.dir.string(), code, rl::exit_code_meaning(code));
  return code;
}

int run_local(const std::vector<Run>& runs, const fs::path& root, const fs::path& sweep, const LocalOptions& o,
              std::size_t& left) {
  std::vector<std::size_t> pending;
  std::size_t unfinished = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (fs::exists(runs[i].dir / "summary.json")) continue;
    ++unfinished;
    if (o.selects(runs[i].seed)) pending.push_back(i);
  }
  fmt::print("{} runs, {} complete, {} to run{}, {} at a time{}\n", runs.size(), runs.size() - unfinished,
             pending.size(), o.seeds.empty() ? "" : fmt::format(" (seeds {})", fmt::join(o.seeds, ", ")), o.jobs,
             o.hours > 0 ? fmt::format(", each only if its estimate ends within {} hours", o.hours) : "");
  std::fflush(stdout);
  const ForwardSignals forward;
  g_stop = 0;
  std::map<pid_t, std::size_t> live;
  std::size_t started_count = 0, done = 0;
  int failed = 0, stopped = 0;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  std::map<pid_t, Clock::time_point> started;
  // The next pending run to start: the first, or with --hours the first that still fits.
  auto next_run = [&]() -> std::ptrdiff_t {
    const double remaining = o.hours * 3600.0 - std::chrono::duration<double>(Clock::now() - start).count();
    for (std::size_t k = 0; k < pending.size(); ++k)
      if (o.hours <= 0 || o.estimate_seconds.at(pending[k]) <= remaining) return static_cast<std::ptrdiff_t>(k);
    return -1;
  };
  while (true) {
    while (!g_stop && static_cast<int>(live.size()) < o.jobs) {
      const std::ptrdiff_t k = next_run();
      if (k < 0) break;
      const std::size_t i = pending[k];
      pending.erase(pending.begin() + k);
      const pid_t pid = spawn(runs[i], root, sweep);
      live[pid] = i;
      started[pid] = Clock::now();
      ++started_count;
    }
    if (live.empty()) break;  // nothing more to start (or stopped)
    int status = 0;
    const pid_t pid = wait_any(status);
    if (pid <= 0 || !live.count(pid)) continue;
    const Run& run = runs[live[pid]];
    const int code = exit_code(status);
    finished(run, sweep, pid, code);
    const double seconds = std::chrono::duration<double>(Clock::now() - started[pid]).count();
    live.erase(pid);
    ++done;
    if (code == rl::kExitStopped) ++stopped;
    else if (code != rl::kExitFinished && code != rl::kExitDiverged) ++failed;
    std::string why;
    if (code != rl::kExitFinished) why = ": " + last_line(log_file(sweep, run, ".log"));
    fmt::print("[{}/{}] {} exit {} ({}) after {:.0f} s{}\n", done, started_count + pending.size(), run.dir.string(),
               code, rl::exit_code_meaning(code), seconds, why);
    std::fflush(stdout);
  }
  left = unfinished - started_count + static_cast<std::size_t>(stopped) + static_cast<std::size_t>(failed);
  if (g_stop || stopped) {
    fmt::print("stopped: {} runs wrote a checkpoint; run the same command again to continue\n", stopped);
    return rl::kExitStopped;
  }
  if (failed) {
    fmt::print("{} runs failed (see `status`); the others are complete\n", failed);
    return rl::kExitInternal;
  }
  if (!pending.empty())
    fmt::print("{} runs not started: by their estimates they would not end within --hours {}\n", pending.size(),
               o.hours);
  return rl::kExitFinished;
}

namespace {
// Copies `from` to `to` unless `to` holds the same bytes; true if it copied. Other bytes: refused.
bool copy_same_or_new(const fs::path& from, const fs::path& to) {
  const std::string bytes = rl::read_file(from);
  if (fs::exists(to)) {
    if (rl::read_file(to) == bytes) return false;
    throw rl::UsageError(fmt::format("{} exists with other bytes than {}; an exported run does not change (delete it "
                                     "to export it again)", to.string(), from.string()));
  }
  fs::create_directories(to.parent_path());
  rl::write_file_atomic(to, bytes);
  return true;
}
}  // namespace

std::size_t export_runs(const std::vector<Run>& runs, const fs::path& root, const fs::path& sweep, const fs::path& to) {
  const fs::path to_sweep = to / fs::relative(sweep, root);
  if (fs::exists(sweep / "experiment.toml")) copy_same_or_new(sweep / "experiment.toml", to_sweep / "experiment.toml");
  std::size_t exported = 0;
  for (const auto& run : runs) {
    if (!fs::exists(run.dir / "summary.json")) continue;
    const fs::path dest = to / fs::relative(run.dir, root);
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(run.dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && (name == "config.toml" || name == "config.json" || name == "summary.json" ||
                                      entry.path().extension() == ".csv"))
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    bool any = false;
    for (const auto& f : files)
      if (f.filename() != "summary.json") any |= copy_same_or_new(f, dest / f.filename());
    any |= copy_same_or_new(run.dir / "summary.json", dest / "summary.json");  // last: it marks the run complete
    exported += any;
  }
  return exported;
}

RunState run_state(const Run& run, const fs::path& sweep) {
  RunState s;
  std::int64_t step = -1;
  rl::CheckpointFolder(run.dir / "checkpoints").newest(step);
  const std::string at = step >= 0 ? fmt::format("checkpoint at step {}", step) : "no checkpoint yet";
  s.steps_done = std::max<std::int64_t>(step, 0);
  if (fs::exists(run.dir / "summary.json")) {
    s.steps_done = run.total_timesteps;
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(rl::read_file(run.dir / "summary.json"));
    } catch (const std::exception&) {
      return {"failed", "summary.json is not valid JSON", 0};
    }
    const bool timed = summary.contains("wall_seconds") && summary["wall_seconds"].is_number();
    if (timed) s.seconds = summary["wall_seconds"].get<double>();
    if (summary.contains("diverged"))
      return {"diverged", summary["diverged"].get<std::string>(), s.steps_done, s.seconds};
    s.state = "done";
    if (summary.contains("best_eval_online") && summary["best_eval_online"].is_number())
      s.detail = fmt::format("best online evaluation {:.1f}", summary["best_eval_online"].get<double>());
    if (timed) s.detail.append(fmt::format("{}{:.0f} s", s.detail.empty() ? "" : "; ", s.seconds));
    return s;
  }
  const fs::path running = log_file(sweep, run, ".running");
  if (fs::exists(running)) {
    std::istringstream in(rl::read_file(running));
    std::string host;
    pid_t pid = 0;
    in >> host >> pid;
    if (host != host_name()) return {"running", "on " + host + ", " + at, s.steps_done};
    if (pid > 0 && ::kill(pid, 0) == 0) return {"running", at, s.steps_done};
  }
  const fs::path exit_file = log_file(sweep, run, ".exit");
  if (fs::exists(exit_file)) {
    const int code = std::atoi(rl::read_file(exit_file).c_str());
    if (code == rl::kExitStopped) return {"stopped", at, s.steps_done};
    return {"failed", fmt::format("exit {} ({}): {}", code, rl::exit_code_meaning(code),
                                  last_line(log_file(sweep, run, ".log"))),
            s.steps_done};
  }
  if (fs::exists(run.dir / "config.toml")) return {"interrupted", at, s.steps_done};
  return {"pending", "", 0};
}

int print_status(const std::vector<Run>& runs, const fs::path& sweep) {
  std::map<std::string, int> counts;
  std::int64_t steps = 0, total = 0;
  double seconds = 0;
  for (const auto& run : runs) {
    const RunState s = run_state(run, sweep);
    ++counts[s.state];
    steps += s.steps_done;
    seconds += s.seconds;
    total += run.total_timesteps;
    fmt::print("{:<11} {}{}\n", s.state, run.dir.string(), s.detail.empty() ? "" : "  (" + s.detail + ")");
  }
  std::string line;
  for (const char* state : {"done", "diverged", "running", "stopped", "interrupted", "failed", "pending"})
    if (counts[state]) line += fmt::format("{}{} {}", line.empty() ? "" : ", ", counts[state], state);
  fmt::print("{} runs: {}; {} of {} environment steps ({:.1f}%); {:.2f} CPU-hours in the complete runs\n", runs.size(),
             line, steps, total, total ? 100.0 * static_cast<double>(steps) / static_cast<double>(total) : 0.0,
             seconds / 3600.0);
  return 0;
}

}  // namespace ch10
