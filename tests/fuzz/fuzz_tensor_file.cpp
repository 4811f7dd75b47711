// The tensor file format (common/nn/serialize.hpp), which actor.bin, state.bin and replay.bin all
// use. The input is loaded twice: as the actor.bin of a chapter 07 run with `--hidden 4,4` on
// InvertedPendulum (one float tensor), and as a checkpoint state (rl::CheckpointState: a network,
// its Adam moments, integers, a double, a random stream). A wrong file must end in rl::UsageError
// and leave every value as it was; a right one must load and save back to the same bytes. With
// RL_FUZZ_WRITE_SEED=FILE the harness first writes the state file it expects to FILE (the seed
// corpus has it, beside real actor files).
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint_state.hpp"
#include "nn/adam.hpp"
#include "nn/mlp.hpp"
#include "nn/serialize.hpp"
#include "scratch.hpp"

namespace {

// What a load may change, with a way to save it again and to compare it with a copy.
struct Target {
  rl::nn::Mlp actor{{4, 4, 4, 1}, rl::nn::Activation::kRelu, rl::nn::Activation::kTanh};
  rl::nn::Adam adam{actor.parameters().size(), rl::nn::AdamConfig{}};
  std::int64_t step = 300;
  double seconds = 1.5;
  rl::Rng rng{7};
  rl::CheckpointState state;
  Target() {
    actor.parameters().setConstant(0.5f);
    state.network(actor, "actor.");
    state.adam(adam, "actor.");
    state.i64("step", step);
    state.f64("seconds", seconds);
    state.rng("exploration", rng);
  }
  std::string bytes() const {  // every value a load can write, as raw bytes
    std::string b(reinterpret_cast<const char*>(actor.parameters().data()), sizeof(float) * actor.parameters().size());
    b.append(reinterpret_cast<const char*>(&step), 8).append(reinterpret_cast<const char*>(&seconds), 8);
    const rl::Rng::State s = rng.state();
    b.append(reinterpret_cast<const char*>(&s.s), sizeof s.s);
    return b;
  }
};

bool right_checksum(const std::uint8_t* data, std::size_t size) {
  if (size < 8) return false;
  std::uint64_t stored = 0;
  std::memcpy(&stored, data + size - 8, 8);
  return stored == rl::fnv1a64(data, size - 8);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto dir = fuzz::scratch("tensor_file");
  static const bool seeded = [] {
    if (const char* seed = std::getenv("RL_FUZZ_WRITE_SEED")) Target().state.save(seed);
    return true;
  }();
  (void)seeded;
  const std::string input(reinterpret_cast<const char*>(data), size);
  fuzz::write(dir / "input.bin", input);

  // As an actor file.
  Target t;
  const std::string before = t.bytes();
  try {
    rl::nn::load_tensors(dir / "input.bin", rl::nn::network_tensors(t.actor, "actor."));
    if (right_checksum(data, size)) {
      rl::nn::save_tensors(dir / "again.bin", rl::nn::network_tensors(t.actor, "actor."));
      if (rl::read_file(dir / "again.bin") != input) __builtin_trap();  // loaded, but saves other bytes
    }
  } catch (const rl::UsageError&) {
    if (t.bytes() != before) __builtin_trap();  // a refused file changed the network
  }

  // As a checkpoint's state.
  Target u;
  try {
    u.state.load(dir / "input.bin");
    if (right_checksum(data, size)) {
      u.state.save(dir / "again.bin");
      if (rl::read_file(dir / "again.bin") != input) __builtin_trap();
    }
  } catch (const rl::UsageError&) {
    if (u.bytes() != before) __builtin_trap();  // a refused file changed the state
  }
  return 0;
}
