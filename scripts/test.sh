#!/usr/bin/env bash
# The README's test command (and the only thing .ci/run runs): installs what is missing, then
#   1. builds everything with warnings as errors and runs every test not labelled slow;
#   2. builds the unit and exercise tests with AddressSanitizer and UndefinedBehaviorSanitizer and
#      runs them again under them;
#   3. builds the libFuzzer harnesses with clang (tests/fuzz), replays their committed inputs and
#      fuzzes each for a few seconds.
# The first build is the portable one for x86-64-v4 (AVX-512), which made the golden test's bytes;
# on a CPU without AVX-512 it is built for x86-64-v3 instead, and the golden test says why it skips.
#
#   bash scripts/test.sh --light   the light path instead (docs/start_here.md): installs only what
#                                  chapters 01-04 need, builds them (the light preset) and runs their tests
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = --light ]; then
  bash scripts/setup --light
  cmake --preset light
  cmake --build --preset light
  ctest --preset light
  echo "scripts/test.sh --light: all tests of chapters 01-04 passed"
  exit 0
elif [ -n "${1:-}" ]; then
  echo "scripts/test.sh: unknown option '$1'; allowed: --light, or nothing" >&2
  exit 2
fi
bash scripts/setup
cmake --preset ci -DRL_PORTABLE="$(bash scripts/portable_level.sh)"
cmake --build --preset ci
ctest --preset ci
cmake --preset ci-debug
cmake --build --preset ci-debug
ctest --preset ci-debug
cmake --preset fuzz
cmake --build --preset fuzz
ctest --preset fuzz
echo "scripts/test.sh: all tests passed"
