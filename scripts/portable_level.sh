#!/usr/bin/env bash
# Prints the portable build's ISA level for this CPU (the value of -DRL_PORTABLE): x86-64-v4 when
# it has the AVX-512 subsets that level needs (the level the committed data and the golden test's
# bytes were made with), else x86-64-v3. Used by scripts/test.sh and scripts/main.sh.
set -euo pipefail
level=x86-64-v4
for flag in avx512f avx512bw avx512cd avx512dq avx512vl; do
  grep -qw "$flag" /proc/cpuinfo || level=x86-64-v3
done
echo "$level"
