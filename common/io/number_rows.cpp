#include "io/number_rows.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace rl {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

std::vector<std::vector<double>> parse_number_rows(const std::string& text, const std::filesystem::path& path,
                                                   std::size_t per_row, const std::string& units,
                                                   const std::string& per_row_text) {
  std::vector<std::vector<double>> rows;
  std::size_t start = 0;
  for (int number = 1; start < text.size(); ++number) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (trimmed(line).empty()) continue;
    std::vector<double> row;
    for (std::size_t from = 0; from <= line.size();) {
      std::size_t comma = line.find(',', from);
      if (comma == std::string::npos) comma = line.size();
      const std::string cell = trimmed(line.substr(from, comma - from));
      from = comma + 1;
      char* stop = nullptr;
      const double x = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &stop);
      if (cell.empty() || stop != cell.c_str() + cell.size() || !std::isfinite(x))
        throw UsageError(fmt::format("{}:{}: '{}' is not a finite number", path.string(), number, cell));
      row.push_back(x);
    }
    if (row.size() != per_row)
      throw UsageError(fmt::format("{}:{}: {} values, expected {} ({})", path.string(), number, row.size(), per_row,
                                   per_row_text));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw UsageError(fmt::format("{}: no {} in the file", path.string(), units));
  return rows;
}

std::vector<std::vector<double>> read_number_rows(const std::filesystem::path& path, std::size_t per_row,
                                                  const std::string& units, const std::string& per_row_text) {
  if (!std::filesystem::is_regular_file(path)) throw UsageError(fmt::format("cannot open '{}'", path.string()));
  return parse_number_rows(read_file(path), path, per_row, units, per_row_text);
}

}  // namespace rl
