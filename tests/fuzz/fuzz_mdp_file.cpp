// The MDP files of chapters 01 and 02 (--mdp-file; common/tabular/mdp_file.cpp), text and JSON.
// The input's first byte picks the format (even: text, odd: JSON), the rest is the file. A bad file
// must end in rl::UsageError; a loaded MDP must be one the chapters can solve: it passes validate()
// again and its expected rewards are finite.
#include "core/error.hpp"
#include "scratch.hpp"
#include "tabular/mdp.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const auto text = fuzz::scratch("mdp_file") / "fuzz.txt";
  static const auto json = fuzz::scratch("mdp_file") / "fuzz.json";
  const auto& file = data[0] % 2 == 0 ? text : json;
  fuzz::write(file, data + 1, size - 1);
  rl::Mdp m;
  try {
    m = rl::load_mdp(file);
  } catch (const rl::UsageError&) {
    return 0;
  }
  m.validate("a loaded MDP");  // throws (and so fails the harness) if load_mdp let a bad one through
  if (!m.expected_reward().allFinite()) __builtin_trap();
  return 0;
}
