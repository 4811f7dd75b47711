// Files of numbers that a user writes by hand: one row per line, the numbers separated by commas,
// blank lines skipped. The returns `swaptest` reads (one per line) and the actions of
// `tasks rollout` (one per action dimension) are such files.
//
//   auto returns = rl::read_number_rows("online.txt", 1, "returns", "one return per line");
//
// Every problem is a UsageError that names the file, the line and what is allowed.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rl {

// Parses `text` (the contents of `path`, which only names it in messages): every row must hold
// `per_row` finite numbers (`per_row_text` says why, e.g. "one per action dimension"); spaces and
// tabs around a number and a '\r' before the newline are allowed. No rows: "PATH: no UNITS in the file".
std::vector<std::vector<double>> parse_number_rows(const std::string& text, const std::filesystem::path& path,
                                                   std::size_t per_row, const std::string& units,
                                                   const std::string& per_row_text);
// Reads `path` and parses it; a file that cannot be read: "cannot open 'PATH'".
std::vector<std::vector<double>> read_number_rows(const std::filesystem::path& path, std::size_t per_row,
                                                  const std::string& units, const std::string& per_row_text);

}  // namespace rl
