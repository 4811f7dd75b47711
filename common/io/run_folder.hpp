// One run's folder (docs/interfaces.md): config.toml (reproduces the run via --config),
// config.json (every setting, build and machine), the CSV files, summary.json. Every file is
// written atomically. A folder that already holds a run is refused unless --resume is given.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/cli.hpp"
#include "io/csv.hpp"

namespace rl {

// runs/<algo>/<task>/<preset>/seed<k>
std::filesystem::path default_run_path(std::string_view algo, std::string_view task,
                                       std::string_view preset, std::uint64_t seed);

class RunFolder {
 public:
  // Opens the folder of --out (or `default_path` when --out is empty). Without --resume, a folder
  // that exists and is not empty is refused with a UsageError; with --resume it is reopened.
  // Writes config.toml and config.json for a new run. `threads` is recorded in config.json, and
  // so is every key of `extra` (e.g. rl::nn::backend_json(): the network layer's backend).
  static RunFolder open(const Cli& cli, const RunOptions& run, const std::filesystem::path& default_path,
                        int threads = 1, const nlohmann::json& extra = nlohmann::json::object());
  // The checks of open() without creating anything: call it before long work, so that a refused
  // folder is reported at once; open() the folder when there is something to write. Returns true
  // when --resume names a run that is already complete (it has summary.json): the caller should
  // say so and stop, writing nothing.
  [[nodiscard]] static bool preflight(const RunOptions& run, const std::filesystem::path& default_path);
  // preflight(), and when the run is already complete, says so on stdout. Returns true if the
  // caller should stop (exit code 0, nothing written).
  [[nodiscard]] static bool finished_already(const RunOptions& run, const std::filesystem::path& default_path);

  const std::filesystem::path& path() const { return path_; }
  bool resumed() const { return resumed_; }
  std::filesystem::path file(std::string_view name) const { return path_ / name; }

  void write(std::string_view name, std::string_view content) const;  // atomic
  void save(std::string_view name, const CsvTable& table) const;      // atomic
  void save(std::string_view name, const nlohmann::json& json) const; // atomic, pretty-printed

 private:
  RunFolder(std::filesystem::path path, bool resumed) : path_(std::move(path)), resumed_(resumed) {}
  std::filesystem::path path_;
  bool resumed_;
};

}  // namespace rl
