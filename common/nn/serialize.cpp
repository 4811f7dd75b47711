// The tensor file format: write to memory, checksum, write atomically; read all, verify, then copy.
#include "nn/serialize.hpp"

#include <bit>
#include <algorithm>
#include <cstring>
#include <regex>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/atomic_file.hpp"

namespace rl::nn {
namespace {

static_assert(std::endian::native == std::endian::little, "the tensor format is little-endian");
constexpr char kMagic[8] = {'C', 'P', 'G', 'T', 'E', 'N', 'S', '1'};

void put_u64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }

class Reader {
 public:
  Reader(const std::string& bytes, const std::filesystem::path& path) : bytes_(bytes), path_(path) {}
  std::uint64_t u64(const char* what) {
    std::uint64_t v = 0;
    std::memcpy(&v, take(8, what), 8);
    return v;
  }
  const char* take(std::size_t n, const char* what) {
    if (n > bytes_.size() - pos_) fail(fmt::format("truncated while reading {}", what));
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw UsageError(fmt::format("{}: {} (a corrupt file)", path_.string(), problem));
  }
  std::size_t pos() const { return pos_; }

 private:
  const std::string& bytes_;
  const std::filesystem::path& path_;
  std::size_t pos_ = 0;
};

}  // namespace

void save_tensors(const std::filesystem::path& path, const std::vector<NamedTensor>& tensors) {
  std::string out(kMagic, sizeof kMagic);
  put_u64(out, tensors.size());
  for (const auto& t : tensors) {
    put_u64(out, t.name.size());
    out += t.name;
    out += static_cast<char>(t.type);
    put_u64(out, static_cast<std::uint64_t>(t.rows));
    put_u64(out, static_cast<std::uint64_t>(t.cols));
    out.append(static_cast<const char*>(t.data), t.bytes());
  }
  put_u64(out, fnv1a64(out.data(), out.size()));
  write_file_atomic(path, out);
}

namespace {
// load_tensors on a file's bytes, already read (`path` names it in messages).
void load_tensors_from(const std::string& bytes, const std::filesystem::path& path,
                       const std::vector<NamedTensor>& tensors) {
  Reader r(bytes, path);
  if (bytes.size() < sizeof kMagic + 16) r.fail("too short to be a tensor file");
  if (std::memcmp(bytes.data(), kMagic, 7) != 0) r.fail("not a tensor file (bad magic)");
  if (bytes[7] != kMagic[7]) r.fail(fmt::format("unsupported format version '{}' (this build reads '1')", bytes[7]));
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  // The fuzz build (tests/fuzz) reads on past a wrong checksum, so that its mutations reach the parser
  // behind it; every other build refuses the file here.
#ifndef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  if (stored != fnv1a64(bytes.data(), bytes.size() - 8))
    r.fail("checksum mismatch: the file is corrupted or truncated");
#endif

  // First pass: verify every name and shape, and remember where each tensor's data starts.
  r.take(sizeof kMagic, "the magic");
  const std::uint64_t count = r.u64("the tensor count");
  if (count != tensors.size()) r.fail(fmt::format("holds {} tensors, expected {}", count, tensors.size()));
  std::vector<const char*> sources;
  for (const auto& t : tensors) {
    const std::uint64_t name_length = r.u64("a name length");
    const std::string name(r.take(name_length, "a name"), name_length);
    if (name != t.name) r.fail(fmt::format("tensor '{}' found where '{}' was expected", name, t.name));
    const char type = *r.take(1, "a type");
    if (type != static_cast<char>(t.type))
      r.fail(fmt::format("tensor '{}' has type '{}', expected '{}'", name, type, static_cast<char>(t.type)));
    const std::uint64_t rows = r.u64("a shape"), cols = r.u64("a shape");
    if (rows != static_cast<std::uint64_t>(t.rows) || cols != static_cast<std::uint64_t>(t.cols))
      r.fail(fmt::format("tensor '{}' is {}x{}, expected {}x{}", name, rows, cols, t.rows, t.cols));
    sources.push_back(r.take(t.bytes(), "tensor data"));
  }
  if (r.pos() != bytes.size() - 8) r.fail("unexpected bytes after the last tensor");
  // Second pass: everything matched, so copy.
  for (std::size_t i = 0; i < tensors.size(); ++i)
    if (tensors[i].bytes() > 0) std::memcpy(tensors[i].data, sources[i], tensors[i].bytes());
}
}  // namespace

void load_tensors(const std::filesystem::path& path, const std::vector<NamedTensor>& tensors) {
  load_tensors_from(read_file(path), path, tensors);
}

namespace {
const char* activation_name(Activation a) {
  return a == Activation::kRelu ? "relu" : a == Activation::kTanh ? "tanh" : "identity";
}

// The name network_tensors gives: "<prefix>params[<sizes>; <hidden>, <output>]".
SavedNetwork network_from_name(const std::string& name, const Reader& r) {
  static const std::regex form(R"(^(.*)params\[([0-9]+(?:-[0-9]+)+); (relu|tanh|identity), (relu|tanh|identity)\]$)");
  std::smatch m;
  if (!std::regex_match(name, m, form))
    r.fail(
        fmt::format("tensor '{}' is not a network's parameters (<prefix>params[<sizes>; <hidden>, <output>])", name));
  auto activation = [](const std::string& a) {
    return a == "relu" ? Activation::kRelu : a == "tanh" ? Activation::kTanh : Activation::kIdentity;
  };
  std::vector<int> sizes;
  const std::string list = m[2];
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t end = std::min(list.find('-', start), list.size());
    const std::string size = list.substr(start, end - start);
    if (size.size() > 6 || std::stoi(size) < 1)
      r.fail(fmt::format("tensor '{}' has a layer size outside 1..999999", name));
    sizes.push_back(std::stoi(size));
    start = end + 1;
  }
  return {m[1], Mlp(sizes, activation(m[3]), activation(m[4]))};
}
}  // namespace

SavedNetwork load_network(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  Reader r(bytes, path);
  if (bytes.size() < sizeof kMagic + 16 || std::memcmp(bytes.data(), kMagic, 7) != 0) r.fail("not a tensor file");
  r.take(sizeof kMagic, "the magic");
  if (const std::uint64_t count = r.u64("the tensor count"); count != 1)
    r.fail(fmt::format("holds {} tensors; a network file holds 1", count));
  const std::uint64_t name_length = r.u64("a name length");
  SavedNetwork saved = network_from_name(std::string(r.take(name_length, "a name"), name_length), r);
  load_tensors_from(bytes, path, network_tensors(saved.net, saved.prefix));  // the rest: version, shape, checksum
  return saved;
}

std::vector<NamedTensor> network_tensors(Mlp& net, const std::string& prefix) {
  // The architecture is part of the name, so a file from another network is refused by name,
  // even when the parameter counts happen to agree.
  return {tensor(fmt::format("{}params[{}; {}, {}]", prefix, fmt::join(net.sizes(), "-"),
                             activation_name(net.hidden_activation()), activation_name(net.output_activation())),
                 net.parameters())};
}

std::vector<NamedTensor> optimizer_tensors(Adam& adam, const std::string& prefix) {
  return {tensor(prefix + "adam_m", adam.m()), tensor(prefix + "adam_v", adam.v()),
          scalar(prefix + "adam_t", adam.step_count())};
}

}  // namespace rl::nn
