# The whole project: common/ libraries, chapters (built twice: from solutions/ and from exercises/),
# tools, and tests. Every dependency comes from a Debian 12 package (scripts/setup); nothing is downloaded.
cmake_minimum_required(VERSION 3.25)
project(conservative_policy_gradients LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RL_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(RL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RL_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; the fuzz preset) instead of the tests" OFF)
option(RL_LIGHT "Build chapters 01-04 only, which need neither MuJoCo nor PyTorch, Slurm, TOML or OSMesa (scripts/setup --light)" OFF)
option(RL_NATIVE "Compile for this machine's CPU (-march=native)" ON)
# Portable: the same bits on every x86-64 machine of one instruction-set level, whatever its model
# and caches (README.md, "Same bits on another machine"). x86-64-v4 (AVX-512) or x86-64-v3 (AVX2
# and FMA); empty for none. Overrides RL_NATIVE.
set(RL_PORTABLE "" CACHE STRING "Compile for one ISA level (x86-64-v4 or x86-64-v3), fix Eigen's blocking, hold oneDNN to it")
if(RL_PORTABLE AND NOT RL_PORTABLE MATCHES "^x86-64-v[34]$")
  message(FATAL_ERROR "RL_PORTABLE is '${RL_PORTABLE}'; allowed: x86-64-v4, x86-64-v3, or empty")
endif()

# Every executable lands in one bin/ folder of the build (docs/interfaces.md).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(doctest REQUIRED CONFIG)
if(NOT RL_LIGHT)
  find_package(mujoco REQUIRED CONFIG)
endif()
find_package(dnnl 2.6 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem)
find_program(GNUPLOT gnuplot)

include(cmake/warnings.cmake)
include(cmake/exercises.cmake)

# Build information (git revision, compiler) is regenerated on every build, so a run folder never
# records a stale revision. The generated header changes only when the revision does.
add_custom_target(build_info_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${CMAKE_BINARY_DIR}/generated/build_revision.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/build_revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_revision.hpp
  COMMENT "Recording the git revision")

add_subdirectory(common)
add_subdirectory(solutions)
add_subdirectory(chapters)
add_subdirectory(tools)

include(CTest)
if(RL_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(BUILD_TESTING)
  add_subdirectory(tests)
endif()
