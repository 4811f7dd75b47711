// Atomic output files: a reader (or a run killed half-way) sees either the old file or the new one,
// never a half-written file. Write to a temporary file in the same folder, flush it to disk, rename.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace rl {

// Replaces `path` with `content` atomically. Throws rl::IoError (naming the path and the system's
// reason: a missing folder, no permission, a full disk) and removes the temporary file; `path` is
// then as it was. (Tests: RL_TEST_FAIL_WRITE=N fails the N-th write of the process with ENOSPC.)
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// The whole content of a file. Throws UsageError naming the path if it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace rl
