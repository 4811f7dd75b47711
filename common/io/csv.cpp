// CsvTable: header, rows, atomic save.
#include "io/csv.hpp"

#include <stdexcept>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace rl {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvTable: no columns");
}

void CsvTable::check_width(std::size_t n) const {
  if (n != columns_.size()) {
    throw std::invalid_argument(fmt::format("CsvTable: row has {} values, header has {} columns", n,
                                            columns_.size()));
  }
}

std::string CsvTable::str() const {
  std::string text = fmt::format("{}\n", fmt::join(columns_, ","));
  for (const auto& line : lines_) {
    text += line;
    text += '\n';
  }
  return text;
}

void CsvTable::restore(const std::string& text) {
  const std::string header = fmt::format("{}", fmt::join(columns_, ","));
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) throw UsageError("CsvTable::restore: the text does not end with a newline");
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  if (lines.empty() || lines.front() != header)
    throw UsageError("CsvTable::restore: the header is not '" + header + "'");
  lines_.assign(lines.begin() + 1, lines.end());
}

void CsvTable::save(const std::filesystem::path& path) const { write_file_atomic(path, str()); }

}  // namespace rl
