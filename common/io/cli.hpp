// The command line every executable shares (docs/interfaces.md), built on CLI11.
//
//   rl::Cli cli("ch01_value_iteration", "Value Iteration (Algorithm 1) on a tabular MDP");
//   cli.setting("--gamma", cfg.gamma, "discount factor")->check(rl::in_range(0, 1, rl::kOpen));
//   rl::RunOptions& run = cli.run_options();   // --seed --out --resume --config --quiet
//   cli.parse(argc, argv);                     // bad input: UsageError (exit 2); --help: Exit{0}
//
// A "setting" is a flag whose value belongs to the run: it goes into config.toml (which
// reproduces the run through --config) and config.json. Flags are kebab-case (--policy-frequency),
// the same names in config files are snake_case (policy_frequency).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace rl {

// Thrown to end the program early with an exit code (for example after printing --help).
struct Exit {
  int code;
};

// What Cli::run_options() fills: --seed, --out, --resume, --quiet and --dry-run. Each field's doc
// is its flag's --help text, in run_options() (cli.cpp).
struct RunOptions {
  std::uint64_t seed = 1;
  std::filesystem::path out;  // empty: the chapter's default folder
  bool resume = false;
  bool quiet = false;
  bool dry_run = false;
};

// A preset: named defaults for some settings, as data. `settings` maps config-file keys
// (snake_case) to values, e.g. {"hidden": [400, 300], "batch_size": 100}. A preset gives the same
// settings whether it is named by --preset or by `preset = "..."` in a --config file; flags given
// explicitly (command line or config file) win over it.
struct Preset {
  std::string name;
  std::string help;           // one line for --help
  nlohmann::json settings;    // an object; every key must be a setting of the program
};

enum Bounds { kClosed = 0, kOpenLow = 1, kOpenHigh = 2, kOpen = 3 };

// Validators with messages that say what is allowed. All of them reject NaN and infinities.
CLI::Validator in_range(double low, double high, Bounds bounds = kClosed);
CLI::Validator at_least(double low);
CLI::Validator positive();
CLI::Validator one_of(std::vector<std::string> allowed);

// Text of a value as config.toml stores it (exact: doubles round-trip to the same bits).
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

template <class T>
std::string toml_value(const T& v) {
  if constexpr (is_vector<T>::value) {
    std::string text = "[";
    for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + toml_value(v[i]);
    return text + "]";
  } else if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (std::is_arithmetic_v<T>) {
    return fmt::format("{}", v);
  } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
    return nlohmann::json(v.string()).dump();
  } else {
    return nlohmann::json(std::string(v)).dump();  // a quoted, escaped string
  }
}

class Cli {
 public:
  Cli(std::string program, std::string description);
  Cli(const Cli&) = delete;
  Cli& operator=(const Cli&) = delete;

  CLI::App& app() { return app_; }
  const std::string& program() const { return program_; }

  // A setting of type T bound to `value`; its current value is the default shown in --help.
  // Numbers are checked before conversion, so "abc", "1.5" for an integer, "nan" or "inf" give
  // a one-line error naming the flag.
  template <class T>
  CLI::Option* setting(const std::string& flag, T& value, const std::string& help) {
    CLI::Option* opt = app_.add_option(flag, value, help)->capture_default_str();
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) opt->check(number_check<T>());
    if constexpr (is_vector<T>::value) {  // a list: "--name 1,2,3" or "--name 1 2 3"; [1, 2, 3] in TOML
      opt->delimiter(',');
      if constexpr (std::is_arithmetic_v<typename T::value_type>) opt->check(number_check<typename T::value_type>());
    }
    add_record(flag, opt, [&value] { return toml_value(value); },
               [&value] {
                 if constexpr (std::is_same_v<T, std::filesystem::path>) return nlohmann::json(value.string());
                 else return nlohmann::json(value);
               },
               [&value](const nlohmann::json& j) {
                 if constexpr (std::is_same_v<T, std::filesystem::path>) value = j.get<std::string>();
                 else value = j.get<T>();
               });
    return opt;
  }
  // A boolean setting given as --name or --no-name.
  CLI::Option* flag_setting(const std::string& flag, bool& value, const std::string& help);
  // A setting that takes one of the names in `names`, bound to the enum `value`: the name is parsed
  // here, once, and the program compares enums. --help, config.toml, config.json, presets and
  // --config use the names; any other text is a one-line error that lists them.
  template <class E>
  CLI::Option* choice(const std::string& flag, E& value, const std::vector<std::pair<std::string, E>>& names,
                      const std::string& help) {
    auto name_of = [names](E e) {
      for (const auto& [n, x] : names)
        if (x == e) return n;
      throw std::logic_error("a choice setting without a name for its value");
    };
    auto value_of = [names](const std::string& text) {
      for (const auto& [n, x] : names)
        if (n == text) return x;
      throw std::logic_error("a choice setting given an unchecked name: " + text);
    };
    std::vector<std::string> allowed;
    for (const auto& nx : names) allowed.push_back(nx.first);
    std::string& text = choice_texts_.emplace_back(name_of(value));  // what CLI11 parses into
    CLI::Option* opt = app_.add_option(flag, text, help)->capture_default_str()->check(one_of(allowed));
    opt->each([&value, value_of](const std::string& t) { value = value_of(t); });
    add_record(flag, opt, [&value, name_of] { return toml_value(name_of(value)); },
               [&value, name_of] { return nlohmann::json(name_of(value)); },
               [&value, &text, value_of](const nlohmann::json& j) {
                 text = j.get<std::string>();
                 value = value_of(text);
               });
    return opt;
  }

  // --preset NAME, bound to `name` (its default), choosing among `table`: register it before the
  // settings the presets name. parse() applies the chosen preset's settings as defaults, whether
  // NAME came from the command line, a --config file or a resumed run's config.toml; --help shows
  // the values of the preset named on the command line or in a --config file as the defaults.
  CLI::Option* presets(std::string& name, std::vector<Preset> table);

  // Adds --seed, --out, --resume, --config, --quiet and --dry-run, and returns the values they fill.
  RunOptions& run_options();

  // Parses the command line. On --resume, the settings saved in the run folder's config.toml are
  // loaded; a flag given on the command line that contradicts them is an error.
  void parse(int argc, const char* const* argv);

  std::string settings_toml() const;     // every setting, one `name = value` line each (an empty list: none)
  nlohmann::json settings_json() const;  // every setting, typed

 private:
  template <class T>
  static CLI::Validator number_check() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
          T parsed{};
          const char* end = text.data() + text.size();
          auto [ptr, ec] = std::from_chars(text.data(), end, parsed);
          if constexpr (std::is_floating_point_v<T>) {
            if (ec != std::errc() || ptr != end || !std::isfinite(parsed))
              return "'" + text + "' is not a finite number";
          } else if constexpr (std::is_unsigned_v<T>) {
            if (ec != std::errc() || ptr != end) return "'" + text + "' is not a whole number >= 0";
          } else {
            if (ec != std::errc() || ptr != end) return "'" + text + "' is not a whole number";
          }
          return "";
        },
        "");  // no description: the type name (FLOAT, INT, UINT) already says it
  }
  void add_record(const std::string& flag, CLI::Option* option, std::function<std::string()> toml,
                  std::function<nlohmann::json()> json, std::function<void(const nlohmann::json&)> assign);
  enum class Help { kNone, kShort, kAll };
  // One CLI11 parse. --help prints and ends the program, unless defer_help: then it is returned.
  Help parse_once(const std::vector<std::string>& args, bool defer_help = false);
  [[noreturn]] void show_help(Help help) const;
  void apply_preset(const std::string& name);  // the base defaults, then the preset's settings
  void check_resume(const std::filesystem::path& saved_path) const;

  struct Record {
    std::string key;  // snake_case
    CLI::Option* option;
    std::function<std::string()> toml;
    std::function<nlohmann::json()> json;
    std::function<void(const nlohmann::json&)> assign;
  };
  std::string program_;
  CLI::App app_;
  std::vector<Record> records_;
  std::deque<std::string> choice_texts_;  // the text of each choice setting (stable addresses)
  RunOptions run_;
  std::filesystem::path config_file_;
  bool has_run_options_ = false;
  std::string* preset_name_ = nullptr;  // set by presets()
  std::vector<Preset> presets_;
  nlohmann::json base_defaults_;        // every setting's value before any preset
};

// For the tools that use CLI11 directly, without Cli (tasks, swaptest, play, ch10_experiments):
// parses argv; --help (and --help-all) print the help and end the program with Exit{0}; any
// parse error is a UsageError, one line that ends "(see --help)".
void parse_app(CLI::App& app, int argc, const char* const* argv);

// The program's name as it was invoked (the file name of argv[0]), for messages and --help.
std::string program_name(const char* argv0);

// --dry-run: prints the settings (config.toml's text) and ends the program with exit code 0. Call
// it after every check of the settings and before anything is written.
void exit_if_dry_run(const Cli& cli, const RunOptions& run);

// Keeps large freed blocks in glibc's heap instead of returning them to the OS (see cli.cpp).
void tune_malloc();

// Runs `body` and turns what escapes it into the project's exit codes: UsageError -> 2 (one line
// on stderr), Exit{code} -> code, any other exception -> 1 with its message. Calls tune_malloc().
int run_main(const std::string& program, const std::function<int()>& body);

}  // namespace rl
