// A run's checkpoints/ folder: one step_<N>/ folder per checkpoint, complete or absent, the newest
// `keep` of them kept. Each holds a MANIFEST, written last, that covers every other file in it:
//
//   rl-checkpoint 2                         the format version (a folder without MANIFEST is format 1:
//   <size> <fnv1a64 hex> <name>             written before it; its state.bin and replay.bin carry
//   ...                                     their own checksums, its CSV files none)
//
// Resuming verifies the newest checkpoint against its manifest before anything is loaded; a
// damaged one (a flipped byte, a cut file, a missing file) is reported in one line and the one
// before it is tried.
//
//   rl::CheckpointFolder checkpoints(folder.file("checkpoints"));
//   checkpoints.write(step, [&](const fs::path& dir) { state.save(dir / "state.bin"); ... });
//   std::int64_t step; const fs::path dir = checkpoints.latest_intact(step, warn);
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace rl {

class CheckpointFolder {
 public:
  static constexpr int kFormat = 2;
  explicit CheckpointFolder(std::filesystem::path dir, int keep = 2) : dir_(std::move(dir)), keep_(keep) {}

  // Writes step_<step>: `fill` writes the files into a temporary folder, then the manifest is
  // written, the folder renamed into place (from here on the checkpoint exists, complete), and all
  // but the newest `keep` checkpoints removed. An error leaves the older checkpoints as they were.
  void write(std::int64_t step, const std::function<void(const std::filesystem::path&)>& fill) const;

  // The newest intact checkpoint, with its step in `step`; an empty path and -1 when there is none.
  // Each checkpoint that fails verify() and has an older one is reported through `warn` (one line:
  // the folder, the file and why) and skipped. All fail: rl::UsageError naming the newest's problem.
  std::filesystem::path latest_intact(std::int64_t& step, const std::function<void(const std::string&)>& warn) const;

  // The newest checkpoint that holds a state.bin, unverified (cheap: for a status line), with its
  // step in `step`; an empty path and -1 when there is none.
  std::filesystem::path newest(std::int64_t& step) const;

  // Removes the temporary folders a killed write left behind.
  void remove_temporaries() const;

  // "" when `checkpoint` is intact; otherwise "FILE: why" (checksum mismatch, size, missing).
  static std::string verify(const std::filesystem::path& checkpoint);

 private:
  std::filesystem::path dir_;
  int keep_;
};

}  // namespace rl
