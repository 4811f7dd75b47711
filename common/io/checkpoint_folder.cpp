// CheckpointFolder: write a checkpoint folder with its manifest, keep the newest few, and find the
// newest one that is intact.
#include "io/checkpoint_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/atomic_file.hpp"

namespace rl {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifest = "MANIFEST";

// A file's size and FNV-1a 64 (hex), read in blocks: a replay buffer of a long run is a gigabyte,
// which need not sit in memory a second time to be checksummed.
struct Digest {
  std::uint64_t size = 0;
  std::string hash;
};
Digest digest(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UsageError("cannot read " + file.string() + ": " + std::strerror(errno));  // as read_file
  std::vector<char> block(1 << 20);
  std::uint64_t h = 0xcbf29ce484222325ULL, size = 0;
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    h = fnv1a64(block.data(), n, h);
    size += n;
  }
  return {size, fmt::format("{:016x}", h)};
}

// The step_<N> folders of `dir`, newest first.
std::vector<std::pair<std::int64_t, fs::path>> checkpoints_in(const fs::path& dir) {
  std::vector<std::pair<std::int64_t, fs::path>> found;
  if (!fs::is_directory(dir)) return found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("step_", 0) != 0 || !entry.is_directory()) continue;
    char* end = nullptr;
    const std::int64_t n = std::strtoll(name.c_str() + 5, &end, 10);
    if (end && *end == '\0' && n >= 0) found.emplace_back(n, entry.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return found;
}

}  // namespace

void CheckpointFolder::write(std::int64_t step, const std::function<void(const fs::path&)>& fill) const {
  fs::create_directories(dir_);
  const fs::path tmp = dir_ / fmt::format(".tmp_step_{}", step);
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fill(tmp);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(tmp))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::string manifest = fmt::format("rl-checkpoint {}\n", kFormat);
  for (const auto& f : files) {
    const Digest d = digest(f);
    manifest.append(fmt::format("{} {} {}\n", d.size, d.hash, f.filename().string()));
  }
  write_file_atomic(tmp / kManifest, manifest);
  const fs::path final_dir = dir_ / fmt::format("step_{}", step);
  fs::remove_all(final_dir);
  fs::rename(tmp, final_dir);  // the checkpoint exists, complete, from here on
  const auto all = checkpoints_in(dir_);
  for (std::size_t i = keep_; i < all.size(); ++i) fs::remove_all(all[i].second);
}

std::string CheckpointFolder::verify(const fs::path& checkpoint) {
  const fs::path manifest_file = checkpoint / kManifest;
  if (!fs::exists(manifest_file)) {  // format 1: the two binary files check themselves when loaded
    for (const char* name : {"state.bin", "replay.bin"})
      if (!fs::exists(checkpoint / name)) return fmt::format("{}: missing", name);
    return "";
  }
  // The manifest is read as write() makes it, line by line, and nothing else is accepted: a line
  // cut short or edited by hand names its number.
  const std::string text = read_file(manifest_file);
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) return "MANIFEST: the last line has no newline (a cut file)";
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  auto digits = [](const std::string& t, std::size_t most) {
    return !t.empty() && t.size() <= most && t.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::string magic = "rl-checkpoint ";
  if (lines.empty() || lines[0].rfind(magic, 0) != 0 || !digits(lines[0].substr(magic.size()), 9))
    return "MANIFEST: not a checkpoint manifest (its first line is not 'rl-checkpoint N')";
  const int format = std::stoi(lines[0].substr(magic.size()));
  if (format > kFormat)
    return fmt::format("MANIFEST: format {} is newer than this build reads (1 to {}); resume it with a newer build",
                       format, kFormat);
  if (format < 2)
    return fmt::format("MANIFEST: format {} has no manifest; this build reads 1 (none) to {}", format, kFormat);
  std::map<std::string, bool> listed;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    const std::size_t a = line.find(' '), b = a == std::string::npos ? a : line.find(' ', a + 1);
    const std::string size = line.substr(0, a);
    const std::string hash = a == std::string::npos ? "" : line.substr(a + 1, b == std::string::npos ? b : b - a - 1);
    const std::string name = b == std::string::npos ? "" : line.substr(b + 1);
    if (!digits(size, 19) || hash.size() != 16 || hash.find_first_not_of("0123456789abcdef") != std::string::npos ||
        name.empty())
      return fmt::format("MANIFEST: line {} is malformed; allowed: SIZE FNV1A64-HEX NAME", k + 1);
    // A plain file name of this folder: a manifest edited by hand must not make --resume read
    // (or trust) a file elsewhere.
    if (name == kManifest || name == "." || name == ".." || name.size() > 255 ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") !=
            std::string::npos)
      return fmt::format(
          "MANIFEST: '{}' is not the name of a file in the checkpoint; allowed: up to 255 letters, digits, "
          "'.', '_', '-'",
          name.substr(0, 300));
    if (listed.count(name)) return fmt::format("MANIFEST: '{}' is listed twice", name);
    listed[name] = true;
    const fs::path f = checkpoint / name;
    if (!fs::exists(f)) return fmt::format("{}: missing", name);
    if (!fs::is_regular_file(f)) return fmt::format("{}: not a regular file", name);
    const Digest d = digest(f);
    if (std::to_string(d.size) != size)
      return fmt::format("{}: {} bytes, the manifest says {} (a cut file)", name, d.size, size);
    if (d.hash != hash) return fmt::format("{}: checksum mismatch (the file was changed or damaged)", name);
  }
  if (!listed.count("state.bin")) return "MANIFEST: lists no state.bin";
  for (const auto& entry : fs::directory_iterator(checkpoint)) {
    const std::string n = entry.path().filename().string();
    if (n != kManifest && !listed.count(n)) return fmt::format("{}: not in the manifest", n);
  }
  return "";
}

fs::path CheckpointFolder::latest_intact(std::int64_t& step,
                                         const std::function<void(const std::string&)>& warn) const {
  step = -1;
  const auto all = checkpoints_in(dir_);
  std::string newest_problem;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& [n, path] = all[i];
    const std::string problem = verify(path);
    if (problem.empty()) {
      step = n;
      return path;
    }
    if (newest_problem.empty()) newest_problem = fmt::format("{}: {}", path.string(), problem);
    if (warn && i + 1 < all.size())
      warn(fmt::format("checkpoint {} is damaged ({}); trying the one before it", path.string(), problem));
  }
  if (!all.empty())
    throw UsageError(fmt::format("no intact checkpoint to resume from: {} (delete the run folder to start again)",
                                 newest_problem));
  return {};
}

fs::path CheckpointFolder::newest(std::int64_t& step) const {
  for (const auto& [n, path] : checkpoints_in(dir_))
    if (fs::exists(path / "state.bin")) {
      step = n;
      return path;
    }
  step = -1;
  return {};
}

void CheckpointFolder::remove_temporaries() const {
  if (!fs::is_directory(dir_)) return;
  for (const auto& entry : fs::directory_iterator(dir_))
    if (entry.path().filename().string().rfind(".tmp_", 0) == 0) fs::remove_all(entry.path());
}

}  // namespace rl
