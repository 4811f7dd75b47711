// Cli: CLI11 with one-line errors, exact config.toml output, snake_case config files, --resume.
#include "io/cli.hpp"

#include <Eigen/Core>

#include <malloc.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace rl {
namespace {

std::string snake(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

// The long name of a flag list such as "-s,--seed": "seed".
std::string long_name(const std::string& flags) {
  std::string best;
  std::stringstream list(flags);
  for (std::string item; std::getline(list, item, ',');) {
    if (item.rfind("--", 0) == 0) return item.substr(2);
    best = item;
  }
  return best;
}

// Config files are written snake_case; CLI11 looks options up by their kebab-case long name.
class SnakeCaseToml : public CLI::ConfigTOML {
 public:
  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    auto list = CLI::ConfigTOML::from_config(input);
    for (auto& item : list) std::replace(item.name.begin(), item.name.end(), '_', '-');
    return list;
  }
};

std::string describe_bounds(double low, double high, Bounds bounds) {
  return fmt::format("{}{}, {}{}", (bounds & kOpenLow) ? "(" : "[", low, high, (bounds & kOpenHigh) ? ")" : "]");
}

bool parse_double(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

// The lines of a settings_toml() text as (key, whole line), in order.
std::vector<std::pair<std::string, std::string>> setting_lines(const std::string& toml) {
  std::vector<std::pair<std::string, std::string>> lines;
  std::istringstream in(toml);
  for (std::string line; std::getline(in, line);) lines.emplace_back(line.substr(0, line.find(" = ")), line);
  return lines;
}

}  // namespace

CLI::Validator in_range(double low, double high, Bounds bounds) {
  const std::string allowed = describe_bounds(low, high, bounds);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!parse_double(text, v)) return "'" + text + "' is not a finite number; allowed: " + allowed;
        const bool low_ok = (bounds & kOpenLow) ? v > low : v >= low;
        const bool high_ok = (bounds & kOpenHigh) ? v < high : v <= high;
        if (!low_ok || !high_ok) return text + " is out of range; allowed: " + allowed;
        return "";
      },
      allowed);
}

CLI::Validator at_least(double low) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!parse_double(text, v) || v < low) return fmt::format("'{}' is not allowed; allowed: >= {}", text, low);
        return "";
      },
      fmt::format(">= {}", low));
}

CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!parse_double(text, v) || v <= 0) return "'" + text + "' is not allowed; allowed: > 0";
        return "";
      },
      "> 0");
}

CLI::Validator one_of(std::vector<std::string> allowed) {
  const std::string list = fmt::format("{}", fmt::join(allowed, ", "));
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) return "";
        return "'" + text + "' is not allowed; allowed: " + list;
      },
      "{" + list + "}");
}

Cli::Cli(std::string program, std::string description)
    : program_(std::move(program)), app_(std::move(description), program_) {
  app_.config_formatter(std::make_shared<SnakeCaseToml>());
  app_.allow_config_extras(CLI::config_extras_mode::error);
  app_.get_formatter()->column_width(34);
}

void Cli::add_record(const std::string& flag, CLI::Option* option, std::function<std::string()> toml,
                     std::function<nlohmann::json()> json, std::function<void(const nlohmann::json&)> assign) {
  records_.push_back({snake(long_name(flag)), option, std::move(toml), std::move(json), std::move(assign)});
}

CLI::Option* Cli::flag_setting(const std::string& flag, bool& value, const std::string& help) {
  const std::string name = long_name(flag);
  // Two flags rather than CLI11's "--x,!--no-x" (whose help shows a confusing "{false}"); only
  // --x is a config-file key ("x = true" or "x = false").
  CLI::Option* opt = app_.add_flag("--" + name, value, help + (value ? " (default: on)" : " (default: off)"));
  app_.add_flag_callback("--no-" + name, [&value] { value = false; }, "the opposite of --" + name)
      ->configurable(false)
      ->excludes(opt);
  add_record(flag, opt, [&value] { return toml_value(value); }, [&value] { return nlohmann::json(value); },
             [&value](const nlohmann::json& j) { value = j.get<bool>(); });
  return opt;
}

CLI::Option* Cli::presets(std::string& name, std::vector<Preset> table) {
  std::vector<std::string> names;
  std::string help = "named defaults:";
  for (const auto& p : table) {
    names.push_back(p.name);
    help += fmt::format("{} {} ({})", names.size() == 1 ? "" : ";", p.name, p.help);
  }
  preset_name_ = &name;
  presets_ = std::move(table);
  return setting("--preset", name, help)->check(one_of(names));
}

void Cli::apply_preset(const std::string& name) {
  const auto p = std::find_if(presets_.begin(), presets_.end(), [&](const Preset& x) { return x.name == name; });
  if (p == presets_.end()) return;  // an unknown name: the check on --preset reports it
  for (auto& r : records_)
    if (r.key != "preset") r.assign(base_defaults_.at(r.key));
  for (const auto& [key, value] : p->settings.items()) {
    const auto r = std::find_if(records_.begin(), records_.end(), [&k = key](const Record& x) { return x.key == k; });
    if (r == records_.end())
      throw std::logic_error("preset " + name + ": '" + key + "' is not a setting of " + program_);
    r->assign(value);
  }
}

RunOptions& Cli::run_options() {
  if (has_run_options_) return run_;
  has_run_options_ = true;
  setting("--seed", run_.seed, "the run's seed; every random stream is derived from it");
  app_.add_option("--out", run_.out, "run folder (default: runs/<algo>/<task>/<preset>/seed<k>)")
      ->configurable(false);
  app_.add_flag("--resume", run_.resume, "continue the run in --out with the settings saved there")
      ->configurable(false);
  app_.add_flag("--quiet", run_.quiet, "no progress line on stderr")->configurable(false);
  app_.add_flag("--dry-run", run_.dry_run, "check every setting, print the config.toml the run would write, and stop")
      ->configurable(false);
  app_.set_config("--config", "", "read settings from a TOML file (the config.toml of a run reproduces it)")
      ->check(CLI::ExistingFile);
  return run_;
}

void parse_app(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    throw Exit{0};
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    throw Exit{0};
  } catch (const CLI::ParseError& e) {
    throw UsageError(std::string(e.what()) + " (see --help)");
  }
}

void Cli::show_help(Help help) const {
  std::cout << (help == Help::kAll ? app_.help("", CLI::AppFormatMode::All) : app_.help());
  throw Exit{0};
}

Cli::Help Cli::parse_once(const std::vector<std::string>& args, bool defer_help) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them in reverse
  try {
    app_.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    if (defer_help) return Help::kShort;
    show_help(Help::kShort);
  } catch (const CLI::CallForAllHelp&) {
    if (defer_help) return Help::kAll;
    show_help(Help::kAll);
  } catch (const CLI::ConfigError& e) {
    std::string what = e.what();
    const std::string prefix = "INI was not able to parse ";
    if (what.rfind(prefix, 0) == 0) what = "unknown setting '" + snake(what.substr(prefix.size())) + "'";
    throw UsageError("--config: " + what + " (see --help for the allowed settings)");
  } catch (const CLI::ExtrasError& e) {
    throw UsageError(std::string(e.what()) + " (see --help for the allowed flags)");
  } catch (const CLI::ParseError& e) {
    // Every message names what is allowed: add the option's type and checks where CLI11 did not.
    std::string what = e.what();
    const auto colon = what.find(": ");
    if (what.find("allowed") == std::string::npos && what.rfind("--", 0) == 0 && colon != std::string::npos) {
      const CLI::Option* opt = app_.get_option_no_throw(what.substr(0, colon));
      if (opt && what.find(opt->get_type_name()) == std::string::npos) what += "; allowed: " + opt->get_type_name();
    }
    throw UsageError(what);
  }
  return Help::kNone;
}

void Cli::parse(int argc, const char* const* argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (preset_name_) base_defaults_ = settings_json();
  // With presets, --help waits until the parse has found the preset (on the command line or in a
  // --config file), so that it shows that preset's values as the defaults.
  if (const Help help = parse_once(args, preset_name_ != nullptr); help != Help::kNone) {
    apply_preset(*preset_name_);
    for (const auto& r : records_) r.option->capture_default_str();
    show_help(help);
  }

  std::filesystem::path saved_path;
  if (has_run_options_ && run_.resume) {
    if (run_.out.empty()) throw UsageError("--resume: give the run folder with --out");
    saved_path = run_.out / "config.toml";
    if (!std::filesystem::exists(saved_path))
      throw UsageError("--resume: " + run_.out.string() + " holds no run (no config.toml)");
    if (app_.get_option("--config")->count() > 0)
      throw UsageError("--resume: do not combine with --config; the run's own config.toml is used");
    // Parse again: the saved settings first, then the command line over them.
    app_.clear();
    args.push_back("--config");
    args.push_back(saved_path.string());
    parse_once(args);
  }
  if (preset_name_) {
    // The preset is known now, wherever it was named: its settings become the defaults, and
    // everything given explicitly is parsed again over them.
    apply_preset(*preset_name_);
    app_.clear();
    parse_once(args);
  }
  if (!saved_path.empty()) check_resume(saved_path);
}

void Cli::check_resume(const std::filesystem::path& saved_path) const {
  const std::string merged = settings_toml();
  const std::string saved = read_file(saved_path);
  if (merged == saved) return;
  const auto given = setting_lines(merged), was = setting_lines(saved);
  for (const auto& [key, line] : given) {
    const auto w = std::find_if(was.begin(), was.end(), [&k = key](const auto& x) { return x.first == k; });
    if (w == was.end()) {
      // A setting added by a later build: its default reproduces the old behaviour, so the run
      // continues; given explicitly, it would change the run.
      const auto r = std::find_if(records_.begin(), records_.end(), [&k = key](const Record& x) { return x.key == k; });
      if (r != records_.end() && r->option->count() > 0)
        throw UsageError("--resume: " + saved_path.string() + " was written by a build without the setting " + key +
                         "; omit it to continue the run with its default, or start a new run");
    } else if (w->second != line) {
      throw UsageError("--resume: the command line changes a saved setting (saved: " + w->second + "; given: " + line +
                       "); omit it or start a new run");
    }
  }
  // Every saved setting is known (the config parser refuses unknown keys) and equal: the files
  // differ only by settings this build added, at their defaults, or by order.
}

std::string Cli::settings_toml() const {
  std::string text;
  for (const auto& r : records_) {
    const std::string value = r.toml();
    if (value == "[]") continue;  // an empty list is left out: read back, its default is the same empty list
    text += r.key + " = " + value + "\n";
  }
  return text;
}

nlohmann::json Cli::settings_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& r : records_) j[r.key] = r.json();
  return j;
}

std::string program_name(const char* argv0) {
  return argv0 ? std::filesystem::path(argv0).filename().string() : std::string("program");
}

void tune_malloc() {
  // NOTE: glibc returns blocks above 128 KiB to the OS on free and maps them again on the next
  // malloc; on this kind of virtual machine every newly touched page costs about 14 us, so a
  // 256x256 float buffer freed and re-allocated in a loop costs about 0.9 ms each time (measured
  // when the project was set up; docs/reference/gemm.md, "Allocation"). Keep such blocks in the heap.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

void fix_blocking() {
#if defined(RL_PORTABLE)
  // Eigen sizes its product blocks from the caches it reads off the CPU, and the blocking decides
  // the order of each sum: on another CPU model, other bits. A portable build gives every machine
  // the same sizes (32 KiB L1, 1 MiB L2 per core, 32 MiB L3: those of the development machines).
  Eigen::setCpuCacheSizes(32 << 10, 1 << 20, 32 << 20);
#endif
}

void exit_if_dry_run(const Cli& cli, const RunOptions& run) {
  if (!run.dry_run) return;
  std::cout << cli.settings_toml();
  throw Exit{0};
}

int run_main(const std::string& program, const std::function<int()>& body) {
  tune_malloc();
  fix_blocking();
  // One line on stderr, "PROGRAM: KIND: MESSAGE", and the code (docs/interfaces.md, "Exit codes").
  auto report = [&](const char* kind, const std::exception& e, int code) {
    std::cerr << program << ": " << kind << ": " << e.what() << "\n";
    return code;
  };
  try {
    return body();
  } catch (const Exit& e) {
    return e.code;
  } catch (const UsageError& e) {
    return report("error", e, kExitBadInput);
  } catch (const IoError& e) {
    return report("error", e, kExitIo);
  } catch (const std::filesystem::filesystem_error& e) {
    return report("error", e, kExitIo);
  } catch (const Diverged& e) {
    return report("diverged", e, kExitDiverged);
  } catch (const Stopped& e) {
    return report("stopped", e, kExitStopped);
  } catch (const std::exception& e) {
    return report("error", e, kExitInternal);
  }
}

}  // namespace rl
