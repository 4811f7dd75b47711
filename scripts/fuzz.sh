#!/usr/bin/env bash
# Fuzzes every parser for a while, two harnesses at a time (tests/fuzz/README.md):
#   bash scripts/fuzz.sh [SECONDS_EACH=600] [HARNESS...]
# Builds the fuzz preset, runs each harness for SECONDS_EACH from its committed corpus and
# regression inputs, and prints one line per harness: executions, coverage (libFuzzer's cov and
# ft), the inputs it kept, and the crashes, timeouts or leaks it wrote to build/fuzz/long/artifacts/.
# A crash ends that harness's run; the input that caused it is named in its log.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
[[ "$seconds" =~ ^[0-9]+$ && "$seconds" -gt 0 ]] || { echo "scripts/fuzz.sh: SECONDS_EACH '$seconds': allowed: a whole number > 0" >&2; exit 2; }
shift || true
all=(tensor_file checkpoint_manifest mdp_file number_rows config experiment)
harnesses=("${@:-${all[@]}}")
for h in "${harnesses[@]}"; do
  [[ " ${all[*]} " == *" $h "* ]] || { echo "scripts/fuzz.sh: unknown harness '$h'; allowed: ${all[*]}" >&2; exit 2; }
done
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz > /dev/null
work=build/fuzz/long
mkdir -p "$work/artifacts"
one() {
  local h=$1 inputs=(tests/fuzz/corpus/$1)
  [ -d "tests/fuzz/regressions/$h" ] && inputs+=("tests/fuzz/regressions/$h")
  rm -rf "$work/found/$h" "$work/artifacts/$h-"* && mkdir -p "$work/found/$h"
  build/fuzz/bin/fuzz_"$h" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/$h-" "$work/found/$h" "${inputs[@]}" > "$work/$h.log" 2>&1 || true
}
export -f one; export work seconds
printf '%s\n' "${harnesses[@]}" | xargs -P 2 -I{} bash -c 'one {}'
printf '%-20s %12s %8s %8s %8s %s\n' harness executions cov ft kept problems
for h in "${harnesses[@]}"; do
  log=$work/$h.log
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo '?')
  ft=$(grep -o 'ft: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo '?')
  kept=$(find "$work/found/$h" -type f | wc -l)
  problems=$(ls "$work/artifacts" | grep -c "^$h-" || true)
  printf '%-20s %12s %8s %8s %8s %s\n' "$h" "$execs" "$cov" "$ft" "$kept" "$problems"
done
