#!/usr/bin/env bash
# Runs bench_td3_update (both backends, three shapes) and writes its table, its breakdown and its
# JSON lines to tools/bench/results/ (the numbers tools/bench/README.md quotes): table.txt and
# latest.jsonl for the release build, table_portable.txt and latest_portable.jsonl for PRESET=portable.
#   [PRESET=release|portable|portable-avx2] bash scripts/bench.sh [SECONDS]   (default 8 s per column and shape)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-8}
preset=${PRESET:-release}
case "$preset" in
  release) suffix="" ;;
  portable | portable-avx2) suffix="_$preset" ;;
  *) echo "scripts/bench.sh: PRESET is '$preset'; allowed: release, portable, portable-avx2" >&2; exit 2 ;;
esac
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset" --target bench_td3_update > /dev/null
bin=build/$preset/bin
out=tools/bench/results
mkdir -p "$out"
{
  echo "# PRESET=$preset bash scripts/bench.sh $seconds   ($(date -u +%Y-%m-%d), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), git $(git describe --always --dirty))"
  "$bin/bench_td3_update" --seconds "$seconds" --breakdown
} > "$out/table$suffix.txt.tmp" && mv "$out/table$suffix.txt.tmp" "$out/table$suffix.txt"
"$bin/bench_td3_update" --seconds "$seconds" --json > "$out/latest$suffix.jsonl.tmp" && mv "$out/latest$suffix.jsonl.tmp" "$out/latest$suffix.jsonl"
cat "$out/table$suffix.txt" "$out/latest$suffix.jsonl"
