// RunFolder: refuse, create or reopen a run folder, and write its files atomically.
#include "io/run_folder.hpp"

#include <cstdio>
#include <stdexcept>
#include <system_error>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/build_info.hpp"

namespace rl {

std::filesystem::path default_run_path(std::string_view algo, std::string_view task,
                                       std::string_view preset, std::uint64_t seed) {
  return std::filesystem::path("runs") / algo / task / preset / ("seed" + std::to_string(seed));
}

bool RunFolder::preflight(const RunOptions& run, const std::filesystem::path& default_path) {
  namespace fs = std::filesystem;
  const fs::path path = run.out.empty() ? default_path : run.out;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (run.resume) {
    if (!exists || !fs::is_directory(path)) throw UsageError("--resume: " + path.string() + " is not a run folder");
    return fs::exists(path / "summary.json", ec);
  }
  if (exists) {
    if (!fs::is_directory(path)) throw UsageError("--out: " + path.string() + " exists and is not a folder");
    if (!fs::is_empty(path))
      throw UsageError("--out: " + path.string() +
                       " already holds a run; pass --resume to continue it, or choose another folder");
  }
  return false;
}

bool RunFolder::finished_already(const RunOptions& run, const std::filesystem::path& default_path) {
  if (!preflight(run, default_path)) return false;
  std::printf("%s is a complete run; nothing to resume\n", (run.out.empty() ? default_path : run.out).c_str());
  return true;
}

RunFolder RunFolder::open(const Cli& cli, const RunOptions& run, const std::filesystem::path& default_path,
                          int threads, const nlohmann::json& extra) {
  namespace fs = std::filesystem;
  if (run.dry_run)  // a program that forgot rl::exit_if_dry_run: never write a run under --dry-run
    throw std::logic_error(
        "--dry-run reached RunFolder::open; the program must call rl::exit_if_dry_run before its work");
  (void)preflight(run, default_path);
  const fs::path path = run.out.empty() ? default_path : run.out;
  if (run.resume) return RunFolder(path, true);
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw UsageError("--out: cannot create " + path.string() + ": " + ec.message());

  RunFolder folder(path, false);
  folder.write("config.toml", cli.settings_toml());
  nlohmann::json config = {
      {"program", cli.program()},
      {"settings", cli.settings_json()},
      {"threads", threads},
      {"build", build_info()},
      {"machine", machine_info()},
  };
  for (const auto& [key, value] : extra.items()) config[key] = value;
  folder.save("config.json", config);
  return folder;
}

void RunFolder::write(std::string_view name, std::string_view content) const {
  write_file_atomic(file(name), content);
}

void RunFolder::save(std::string_view name, const CsvTable& table) const { table.save(file(name)); }

void RunFolder::save(std::string_view name, const nlohmann::json& json) const {
  write(name, json.dump(2) + "\n");
}

}  // namespace rl
