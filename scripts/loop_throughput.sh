#!/usr/bin/env bash
# The training loop's speed against the network benchmark's, on one core, in alternating rounds
# (the machine is noisy): bench_td3_update times chapter 07's TD3 update alone on a fixed batch;
# ch07_td3 runs the whole loop (environment steps, replay sampling, the same updates, and an
# evaluation of both actors every 1,000 steps, five times as often as the default) on Hopper and
# HalfCheetah. Prints each round, the ratio of the best rates, and, measured inside each loop run (so
# free of the machine's drift between runs), the share of its wall time spent in the updates and in
# the evaluations. NOTE: the benchmark's rate is its best of 9 short rounds, the loop's an average
# over the whole run, which biases the first ratio against the loop on a noisy machine; the shares
# are the cleaner measure of the loop's own overhead. Both programs use the network backend named by
# BACKEND (onednn, the default, or eigen; passed as --backend). Writes
# tools/bench/results/loop_${BACKEND}.txt, so that the two backends' results can be kept side by side.
#   [BACKEND=eigen|onednn] bash scripts/loop_throughput.sh [ROUNDS] [STEPS]   (defaults 3 and 6000; about 5 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
steps=${2:-6000}
backend=${BACKEND:-onednn}
case $backend in
  eigen | onednn) ;;
  *) echo "loop_throughput.sh: BACKEND must be eigen or onednn, not '$backend'" >&2; exit 2 ;;
esac
bin=build/release/bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=tools/bench/results
mkdir -p "$out"
{
  echo "# BACKEND=$backend bash scripts/loop_throughput.sh $rounds $steps   ($(date -u +%Y-%m-%d), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), git $(git describe --always --dirty))"
  for task in Hopper HalfCheetah; do
    best_bench=0
    best_loop=0
    for r in $(seq "$rounds"); do
      # One JSON row per backend asked for; keep only this backend's.
      bench=$("$bin/bench_td3_update" --task "$task" --backend "$backend" --no-torch --seconds 3 --json |
              grep -F "\"backend\":\"$backend\"" | sed -n 's/.*"steps_per_s":\([0-9.e+]*\).*/\1/p')
      [[ -n $bench ]] || { echo "loop_throughput.sh: no $backend row from bench_td3_update" >&2; exit 1; }
      rm -rf "$tmp/run"
      # 1,000 random steps, then (steps - 1000) steps with one update each.
      "$bin/ch07_td3" --task "$task" --total-timesteps "$steps" --random-steps 1000 --learning-starts 1000 \
          --eval-freq 1000 --backend "$backend" --out "$tmp/run" --quiet > /dev/null
      loop=$(sed -n 's/.*"steps_per_second": *\([0-9.e+]*\).*/\1/p' "$tmp/run/summary.json")
      # In the same run: the share of the loop's wall time spent inside the updates and the evaluations.
      share=$(awk -F': ' '/"update_seconds"/ { u = $2 + 0 } /"evaluation_seconds"/ { e = $2 + 0 } /"wall_seconds"/ { w = $2 + 0 }
                         END { printf "updates %.1f%%, evaluations %.1f%%, the rest %.1f%% of the loop", 100 * u / w, 100 * e / w, 100 * (1 - (u + e) / w) }' \
              "$tmp/run/summary.json")
      echo "$task $backend round $r: benchmark $bench updates/s, whole loop $loop steps/s ($share)"
      best_bench=$(awk -v a="$best_bench" -v b="$bench" 'BEGIN { print (b > a ? b : a) }')
      best_loop=$(awk -v a="$best_loop" -v b="$loop" 'BEGIN { print (b > a ? b : a) }')
    done
    awk -v b="$best_bench" -v l="$best_loop" -v t="$task" -v k="$backend" \
      'BEGIN { printf "%s %s: best loop %.1f steps/s / best benchmark %.1f updates/s = %.3f (loop time for 1M steps: %.1f h)\n", t, k, l, b, l / b, 1e6 / l / 3600 }'
  done
} | tee "$out/loop_$backend.txt.tmp"
mv "$out/loop_$backend.txt.tmp" "$out/loop_$backend.txt"
