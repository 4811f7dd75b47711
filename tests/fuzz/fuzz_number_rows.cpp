// The files of numbers users write by hand (common/io/number_rows.hpp): the returns `swaptest`
// reads and the actions of `tasks rollout`. The input's first byte is the numbers a row must hold
// (1 to 8: swaptest asks for 1, Ant's actions are 8), the rest is the file. A bad file must end in
// rl::UsageError; a good one gives rows of that many finite numbers.
#include <cmath>

#include "core/error.hpp"
#include "io/number_rows.hpp"
#include "scratch.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const auto file = fuzz::scratch("number_rows") / "numbers.csv";
  const std::size_t per_row = 1 + data[0] % 8;
  fuzz::write(file, data + 1, size - 1);
  try {
    for (const auto& row : rl::read_number_rows(file, per_row, "numbers", "fuzzing")) {
      if (row.size() != per_row) __builtin_trap();
      for (double x : row)
        if (!std::isfinite(x)) __builtin_trap();
    }
  } catch (const rl::UsageError&) {
  }
  return 0;
}
