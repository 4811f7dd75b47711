// build_info(): versions from the headers we were compiled against; revision from the build.
#include "io/build_info.hpp"

#include <fstream>
#include <thread>

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <fmt/format.h>
#ifndef RL_NO_MUJOCO
#include <mujoco/mujoco.h>
#endif

#include "build_revision.hpp"

#ifndef RL_BUILD_TYPE
#define RL_BUILD_TYPE "unknown"
#endif

namespace rl {

nlohmann::json build_info() {
  return {
      {"git_revision", RL_GIT_REVISION},
      {"build_type", RL_BUILD_TYPE},
      {"compiler", fmt::format("{} {}",
#if defined(__clang__)
                               "clang",
#else
                               "gcc",
#endif
                               __VERSION__)},
      {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
#ifdef RL_NO_MUJOCO
      {"mujoco", "none (the light build)"},
#else
      {"mujoco", fmt::format("{}.{}.{}", mjVERSION_HEADER / 100, mjVERSION_HEADER / 10 % 10, mjVERSION_HEADER % 10)},
#endif
      {"fmt", fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100)},
      {"cli11", CLI11_VERSION},
      {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                    NLOHMANN_JSON_VERSION_PATCH)},
      {"boost", BOOST_LIB_VERSION},
      // The instruction set the code was compiled for: "x86-64-v4" or "x86-64-v3" for a portable
      // build (the same bits on every such machine), "native" for -march=native (this CPU model only).
#if defined(RL_PORTABLE)
      {"isa", RL_PORTABLE},
#else
      {"isa", "native"},
#endif
  };
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

nlohmann::json machine_info() {
  return {{"cpu_model", cpu_model()}, {"hardware_threads", std::thread::hardware_concurrency()}};
}

}  // namespace rl
