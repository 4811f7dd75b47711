// Saving and loading named float tensors: network parameters, optimiser moments, anything a
// checkpoint needs. A versioned binary format with a checksum:
//
//   "CPGTENS1"                      8 bytes: magic and format version 1
//   u64 count                       number of tensors
//   count x { u64 name_length, name bytes, u8 type ('f' float32, 'q' int64), u64 rows, u64 cols,
//             rows*cols values (column-major) }
//   u64 checksum                    FNV-1a 64 of every byte before it
//   (all integers and floats little-endian)
//
// Loading verifies the whole file (size, magic, version, checksum, every name and shape against
// what the caller expects) before it changes anything: a truncated, corrupted or mismatched file
// is refused with an error naming the file and the problem, never half-loaded.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "nn/adam.hpp"
#include "nn/mlp.hpp"

namespace rl::nn {

struct NamedTensor {
  enum Type : char { kFloat32 = 'f', kInt64 = 'q' };
  std::string name;
  Type type;
  void* data;  // where the values live (read when saving, written when loading)
  Eigen::Index rows, cols;
  std::size_t bytes() const { return static_cast<std::size_t>(rows * cols) * (type == kFloat32 ? 4 : 8); }
};
inline NamedTensor tensor(std::string name, Vector& v) {
  return {std::move(name), NamedTensor::kFloat32, v.data(), v.size(), 1};
}
inline NamedTensor scalar(std::string name, std::int64_t& x) {
  return {std::move(name), NamedTensor::kInt64, &x, 1, 1};
}

void save_tensors(const std::filesystem::path& path, const std::vector<NamedTensor>& tensors);  // atomic
// Throws std::runtime_error (message: path and problem) if the file does not match `tensors`.
void load_tensors(const std::filesystem::path& path, const std::vector<NamedTensor>& tensors);

// The tensors of a network ("<prefix>params[<sizes>; <hidden>, <output>]", e.g.
// "critic.params[23-256-256-1; relu, identity]": the architecture is checked by name) and of an
// optimiser ("<prefix>adam_m", "<prefix>adam_v", and its step count "<prefix>adam_t").
std::vector<NamedTensor> network_tensors(Mlp& net, const std::string& prefix);
std::vector<NamedTensor> optimizer_tensors(Adam& adam, const std::string& prefix);

// A file that holds one network's tensors, as save_tensors(path, network_tensors(net, prefix))
// writes it (a run's actor.bin), read back without knowing the network in advance: the
// architecture comes from the tensor's name. Throws UsageError naming the file and the problem.
struct SavedNetwork {
  std::string prefix;  // "actor.", "actor_target.", ...
  Mlp net;
};
SavedNetwork load_network(const std::filesystem::path& path);

}  // namespace rl::nn
