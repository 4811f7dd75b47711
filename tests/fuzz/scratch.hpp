// What every harness shares: a scratch folder of its own, and the input written to a file in it
// (the parsers read files, as the programs do).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fuzz {

// $TMPDIR/rl-fuzz-<harness>-<pid>/, made once per process; libFuzzer's -jobs each get their own.
inline const std::filesystem::path& scratch(const char* harness) {
  static const std::filesystem::path dir = [&] {
    auto d =
        std::filesystem::temp_directory_path() / (std::string("rl-fuzz-") + harness + "-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline void write(const std::filesystem::path& file, const std::string& text) {
  write(file, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

}  // namespace fuzz
