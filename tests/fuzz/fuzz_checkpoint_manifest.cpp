// A checkpoint's MANIFEST (common/io/checkpoint_folder.hpp), which --resume reads before anything
// else. The input is the MANIFEST of a checkpoint folder that holds a state.bin and an episodes.csv;
// verify() must answer "" (intact) or one line naming the file and why, and never look outside
// the folder. With RL_FUZZ_WRITE_SEED=FILE, the harness first writes the manifest that
// CheckpointFolder::write makes for that folder to FILE (the seed corpus has it).
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_folder.hpp"
#include "scratch.hpp"

namespace {

const std::filesystem::path& checkpoint() {
  static const std::filesystem::path dir = [] {
    const auto root = fuzz::scratch("checkpoint_manifest");
    const rl::CheckpointFolder folder(root / "checkpoints");
    folder.write(1000, [](const std::filesystem::path& d) {
      fuzz::write(d / "state.bin", std::string("CPGTENS1 a state, any bytes"));
      fuzz::write(d / "episodes.csv", std::string("episode,step,return\n1,1000,12.5\n"));
    });
    std::int64_t step = 0;
    const auto made = folder.newest(step);
    if (const char* seed = std::getenv("RL_FUZZ_WRITE_SEED")) fuzz::write(seed, rl::read_file(made / "MANIFEST"));
    // A file beside the checkpoint, which a manifest naming "../outside" must not reach.
    fuzz::write(root / "checkpoints" / "outside", std::string("not part of the checkpoint"));
    return made;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = checkpoint();
  fuzz::write(dir / "MANIFEST", data, size);
  const std::string problem = rl::CheckpointFolder::verify(dir);
  if (problem.find('\n') != std::string::npos) __builtin_trap();  // one line
  if (problem.empty() && std::string(reinterpret_cast<const char*>(data), size).find("outside") != std::string::npos)
    __builtin_trap();  // a file outside the folder passed as part of it
  return 0;
}
