// --config files (common/io/cli.hpp: TOML read by CLI11), as ch07_td3 reads them: its presets,
// the loop's and TD3's settings. A bad file must end in rl::UsageError (or rl::Exit, for a file
// that asks for help). An accepted one must pass check_loop_config or fail it with UsageError, and
// the config.toml it makes must read back to itself: config.toml reproduces a run.
#include "06_ddpg/train_loop.hpp"
#include "07_td3/settings.hpp"
#include "core/error.hpp"
#include "scratch.hpp"

namespace {

// ch07_td3's command line (chapters/07_td3/main.cpp), parsed from `--config FILE`; returns config.toml's text.
std::string settings_of(const std::filesystem::path& file) {
  ch07::Td3Config td3;
  ch06::LoopConfig loop;
  std::string preset = "td3-current";
  rl::Cli cli("ch07_td3", "fuzzing --config");
  cli.presets(preset, ch07::td3_presets());
  ch06::add_loop_settings(cli, loop);
  ch07::add_td3_settings(cli, td3);
  cli.run_options();
  const std::string name = file.string();
  const char* argv[] = {"ch07_td3", "--config", name.c_str()};
  cli.parse(3, argv);
  ch06::check_loop_config(loop);
  return cli.settings_toml();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto file = fuzz::scratch("config") / "config.toml";
  static const auto again = fuzz::scratch("config") / "again.toml";
  fuzz::write(file, data, size);
  std::string saved;
  try {
    saved = settings_of(file);
  } catch (const rl::UsageError&) {
    return 0;
  } catch (const rl::Exit&) {
    return 0;
  }
  fuzz::write(again, saved);
  if (settings_of(again) != saved) __builtin_trap();  // config.toml did not reproduce the settings
  return 0;
}
