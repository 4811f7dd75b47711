// The shared command line: one-line errors naming the flag, config.toml round trips, --resume.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/cli.hpp"

namespace {

struct Settings {
  double gamma = 0.99;
  int iterations = 10;
  std::string task = "FrozenLake4x4";
  bool slippery = true;
  std::vector<double> gammas = {0.5, 0.9};
};

// The Cli binds references to the settings, so both live on the heap: moving a Parsed keeps them valid.
struct Parsed {
  std::unique_ptr<Settings> settings = std::make_unique<Settings>();
  Settings& s = *settings;
  std::unique_ptr<rl::Cli> cli;
  rl::RunOptions* run = nullptr;
};

Parsed parse(std::vector<std::string> args) {
  Parsed p;
  p.cli = std::make_unique<rl::Cli>("prog", "test program");
  p.cli->setting("--gamma", p.s.gamma, "discount")->check(rl::in_range(0, 1, rl::kOpen));
  p.cli->setting("--iterations", p.s.iterations, "n")->check(rl::at_least(1));
  p.cli->setting("--task", p.s.task, "task")->check(rl::one_of({"FrozenLake4x4", "Gridworld"}));
  p.cli->flag_setting("--slippery", p.s.slippery, "slippery");
  p.cli->setting("--gammas", p.s.gammas, "list")->check(rl::in_range(0, 1, rl::kOpen));
  p.run = &p.cli->run_options();
  std::vector<const char*> argv = {"prog"};
  for (const auto& a : args) argv.push_back(a.c_str());
  p.cli->parse(static_cast<int>(argv.size()), argv.data());
  return p;
}

// The same program with presets: "fast" and "careful" set iterations and gamma; "careful" also
// turns off slippery. The preset is registered before the settings it names.
struct PresetParsed {
  std::unique_ptr<Settings> settings = std::make_unique<Settings>();
  Settings& s = *settings;
  std::unique_ptr<std::string> preset = std::make_unique<std::string>("fast");
  std::unique_ptr<rl::Cli> cli;
};

PresetParsed parse_with_presets(std::vector<std::string> args, nlohmann::json careful = {{"iterations", 50},
                                                                                          {"gamma", 0.999},
                                                                                          {"slippery", false}}) {
  PresetParsed p;
  p.cli = std::make_unique<rl::Cli>("prog", "test program");
  p.cli->presets(*p.preset,
                 {{"fast", "few iterations", {{"iterations", 3}, {"gamma", 0.9}}}, {"careful", "many", careful}});
  p.cli->setting("--gamma", p.s.gamma, "discount")->check(rl::in_range(0, 1, rl::kOpen));
  p.cli->setting("--iterations", p.s.iterations, "n")->check(rl::at_least(1));
  p.cli->flag_setting("--slippery", p.s.slippery, "slippery");
  p.cli->run_options();
  std::vector<const char*> argv = {"prog"};
  for (const auto& a : args) argv.push_back(a.c_str());
  p.cli->parse(static_cast<int>(argv.size()), argv.data());
  return p;
}

std::string error_of(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const rl::UsageError& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("rl_test_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST_SUITE("common") {
  TEST_CASE("cli: values and defaults") {
    auto p = parse({"--gamma", "0.5", "--no-slippery", "--seed", "7", "--gammas", "0.1,0.2"});
    CHECK(p.s.gamma == 0.5);
    CHECK_FALSE(p.s.slippery);
    CHECK(p.run->seed == 7);
    CHECK(p.s.gammas == std::vector<double>{0.1, 0.2});
    CHECK(p.s.iterations == 10);
  }

  TEST_CASE("cli: every kind of bad value gives one line that names the flag and what is allowed") {
    struct Case {
      std::vector<std::string> args;
      std::string must_contain;
    };
    const std::vector<Case> cases = {
        {{"--gamma", "2"}, "--gamma"},       {{"--gamma", "1"}, "(0, 1)"},
        {{"--gamma", "nan"}, "--gamma"},     {{"--gamma", "inf"}, "not a finite number"},
        {{"--gamma", "abc"}, "--gamma"},     {{"--iterations", "1.5"}, "--iterations"},
        {{"--iterations", "0"}, ">= 1"},     {{"--task", "Foo"}, "allowed: FrozenLake4x4, Gridworld"},
        {{"--bogus"}, "--bogus"},            {{"--seed", "-1"}, "--seed"},
        {{"--seed", "x"}, "--seed"},         {{"--gammas", "0.5,7"}, "--gammas"},
        {{"--gamma"}, "--gamma"},
    };
    for (const auto& c : cases) {
      CAPTURE(c.args[0]);
      const std::string message = error_of(c.args);
      CHECK(message.find(c.must_contain) != std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
    }
  }

  TEST_CASE("cli: --help ends the program with exit code 0") {
    bool exited = false;
    try {
      parse({"--help"});
    } catch (const rl::Exit& e) {
      exited = e.code == 0;
    }
    CHECK(exited);
  }

  TEST_CASE("cli: config.toml reproduces every setting exactly, snake_case keys") {
    auto a = parse({"--gamma", "0.123456789012345678", "--task", "Gridworld", "--no-slippery", "--seed", "5"});
    const std::string toml = a.cli->settings_toml();
    CHECK(toml.find("gamma = 0.12345678901234568\n") != std::string::npos);
    CHECK(toml.find("slippery = false\n") != std::string::npos);
    CHECK(toml.find("task = \"Gridworld\"\n") != std::string::npos);
    const auto dir = temp_dir("config");
    rl::write_file_atomic(dir / "config.toml", toml);
    auto b = parse({"--config", (dir / "config.toml").string()});
    CHECK(b.cli->settings_toml() == toml);
    CHECK(b.s.gamma == a.s.gamma);  // bit for bit
    CHECK(b.cli->settings_json() == a.cli->settings_json());
    // A flag after --config overrides the file.
    auto c = parse({"--config", (dir / "config.toml").string(), "--gamma", "0.5"});
    CHECK(c.s.gamma == 0.5);
    std::filesystem::remove_all(dir);
  }

  TEST_CASE("cli: an unknown setting in a config file is refused by name") {
    const auto dir = temp_dir("extras");
    rl::write_file_atomic(dir / "bad.toml", "gamma = 0.5\nwarp_speed = 9\n");
    const std::string message = error_of({"--config", (dir / "bad.toml").string()});
    CHECK(message.find("warp_speed") != std::string::npos);
    rl::write_file_atomic(dir / "bad2.toml", "gamma = 7\n");
    CHECK(error_of({"--config", (dir / "bad2.toml").string()}).find("--gamma") != std::string::npos);
    std::filesystem::remove_all(dir);
  }

  TEST_CASE("cli: a preset gives the same settings from --preset and from a config file") {
    const auto dir = temp_dir("presets");
    auto by_default = parse_with_presets({});
    CHECK(by_default.s.iterations == 3);
    CHECK(by_default.s.gamma == 0.9);
    auto by_flag = parse_with_presets({"--preset", "careful"});
    CHECK(by_flag.s.iterations == 50);
    CHECK(by_flag.s.gamma == 0.999);
    CHECK_FALSE(by_flag.s.slippery);
    rl::write_file_atomic(dir / "p.toml", "preset = \"careful\"\n");
    auto by_file = parse_with_presets({"--config", (dir / "p.toml").string()});
    CHECK(by_file.cli->settings_toml() == by_flag.cli->settings_toml());
    // Explicit values win over the preset, from the file or the command line, in any order.
    rl::write_file_atomic(dir / "q.toml", "preset = \"careful\"\niterations = 7\n");
    auto mixed = parse_with_presets({"--gamma", "0.5", "--config", (dir / "q.toml").string()});
    CHECK(mixed.s.iterations == 7);
    CHECK(mixed.s.gamma == 0.5);
    CHECK_FALSE(mixed.s.slippery);
    // --resume of a careful run: the saved file names the preset; its values come back.
    std::filesystem::create_directories(dir / "run");
    rl::write_file_atomic(dir / "run" / "config.toml", by_flag.cli->settings_toml());
    auto resumed = parse_with_presets({"--out", (dir / "run").string(), "--resume"});
    CHECK(resumed.cli->settings_toml() == by_flag.cli->settings_toml());
    CHECK_THROWS_AS(parse_with_presets({"--out", (dir / "run").string(), "--resume", "--preset", "fast"}),
                    rl::UsageError);
    std::filesystem::remove_all(dir);
  }

  TEST_CASE("cli: presets are checked: an unknown name is bad input, an unknown key a bug") {
    try {
      parse_with_presets({"--preset", "reckless"});
      FAIL("an unknown preset was accepted");
    } catch (const rl::UsageError& e) {
      CHECK(std::string(e.what()).find("allowed: fast, careful") != std::string::npos);
    }
    CHECK_THROWS_AS(parse_with_presets({"--preset", "careful"}, {{"warp_speed", 9}}), std::logic_error);
  }

  TEST_CASE("cli: --resume loads the saved settings and refuses contradictions") {
    const auto dir = temp_dir("resume");
    auto a = parse({"--gamma", "0.3", "--iterations", "4"});
    rl::write_file_atomic(dir / "config.toml", a.cli->settings_toml());
    auto b = parse({"--out", dir.string(), "--resume"});
    CHECK(b.s.gamma == 0.3);
    CHECK(b.s.iterations == 4);
    auto c = parse({"--out", dir.string(), "--resume", "--gamma", "0.3"});  // the same value is fine
    CHECK(c.s.gamma == 0.3);
    CHECK(error_of({"--out", dir.string(), "--resume", "--gamma", "0.4"}).find("gamma") != std::string::npos);
    CHECK(error_of({"--out", (dir / "nothing").string(), "--resume"}).find("holds no run") != std::string::npos);
    std::filesystem::remove_all(dir);
  }

  TEST_CASE("cli: --resume of a run saved by a build with fewer settings continues while they keep their defaults") {
    const auto dir = temp_dir("resume_old_build");
    const std::string toml = parse({"--gamma", "0.3"}).cli->settings_toml();
    const auto at = toml.find("iterations = ");
    REQUIRE(at != std::string::npos);
    std::string older = toml;
    older.erase(at, toml.find('\n', at) + 1 - at);  // as if this build had added --iterations since
    rl::write_file_atomic(dir / "config.toml", older);
    auto resumed = parse({"--out", dir.string(), "--resume"});  // the new setting at its default: fine
    CHECK(resumed.s.gamma == 0.3);
    CHECK(resumed.s.iterations == Settings{}.iterations);
    // Given explicitly, the new setting would change the run: refused, by name.
    const std::string message = error_of({"--out", dir.string(), "--resume", "--iterations", "9"});
    CHECK(message.find("written by a build without the setting iterations;") != std::string::npos);
    CHECK(message.find("changes a saved setting") == std::string::npos);
    std::filesystem::remove_all(dir);
  }
}
