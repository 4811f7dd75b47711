// A long-format CSV table (docs/interfaces.md): a header row, then one row per event. Rows are
// kept in memory and the whole file is written atomically by save(), so a file on disk is always
// complete. Doubles are written with the shortest text that reads back to the same bits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace rl {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);

  // Appends one row; the number of values must equal the number of columns.
  template <class... Values>
  void row(const Values&... values) {
    static_assert(sizeof...(Values) > 0);
    check_width(sizeof...(Values));
    std::string line;
    bool first = true;
    ((line += (first ? "" : ","), line += fmt::format("{}", values), first = false), ...);
    lines_.push_back(std::move(line));
  }

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t size() const { return lines_.size(); }
  std::string str() const;                            // header and rows, '\n' after each
  void save(const std::filesystem::path& path) const;  // atomic
  // Replaces the rows with those of `text` (what str() wrote, for resuming from a checkpoint).
  // Throws std::runtime_error if its header differs from this table's columns.
  void restore(const std::string& text);

 private:
  void check_width(std::size_t n) const;
  std::vector<std::string> columns_;
  std::vector<std::string> lines_;
};

}  // namespace rl
