// Chapter 10's experiment files (chapters/10_experiments/experiment.hpp: TOML read by toml++).
// The input is loaded as an experiment file, then planned at each of its scales, as `plan` and
// `run` do. A bad file must end in rl::UsageError, at loading or at planning; a plan's runs have
// the tasks and seeds the file names.
#include <algorithm>

#include "10_experiments/experiment.hpp"
#include "core/error.hpp"
#include "scratch.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto file = fuzz::scratch("experiment") / "fuzzed.toml";
  fuzz::write(file, data, size);
  ch10::Experiment e;
  try {
    e = ch10::load_experiment_file(file);
  } catch (const rl::UsageError&) {
    return 0;
  }
  for (const auto& [scale, s] : e.scales) {
    try {
      for (const auto& run : ch10::plan(e, scale, "/nonexistent/root"))
        if (std::find(e.tasks.begin(), e.tasks.end(), run.task) == e.tasks.end()) __builtin_trap();
    } catch (const rl::UsageError&) {
    }
  }
  return 0;
}
