#!/usr/bin/env bash
# What evaluation costs the training loop. Chapter 09's C-TD3 (--preset ctd3) evaluates both actors on
# 10 episodes every 1,000 steps; chapter 07's TD3 (--preset td3-2018) on 10 each every 5,000. For each
# task, with the same STEPS (1,000 random steps, then one update a step), it runs (a)
# ch09_conservative_td3 --preset ctd3, (b) ch07_td3 --preset td3-2018 and (c) (b) with --eval-freq
# 1000000000. The loop always evaluates at step 0 and after a last step that was no evaluation, so (c)
# still has those two evaluations: it is the loop with almost no evaluation. From each summary.json:
# the loop rate (steps_per_second), the C-TD3/TD3 rate ratios, and the share of wall time spent
# evaluating (evaluation_seconds / wall_seconds). For C-TD3 also the evaluation's cost against the
# physics floor: evaluation_seconds / (evaluation steps / the rate of `tasks speed T`), the evaluation
# steps being the sum of evaluations.csv's length (summary.json counts them only with --eval-in-budget).
# Untrained Hopper and Ant actors fall early, so their evaluation episodes are short; HalfCheetah's
# always last 1,000 steps: the table gives the mean length. JOBS=2 runs two at a time (faster, but they
# disturb each other's timings). Writes tools/bench/results/eval_cost_${BACKEND}.txt.
#   [TASKS="Hopper HalfCheetah Ant"] [BACKEND=eigen|onednn] [STEPS=6000] [JOBS=1|2] [RL_BIN=build/release/bin] \
#     bash scripts/eval_cost.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tasks=${TASKS:-Hopper HalfCheetah Ant}
backend=${BACKEND:-eigen}
steps=${STEPS:-6000}
njobs=${JOBS:-1}
bin=${RL_BIN:-build/release/bin}
case $backend in
  eigen | onednn) ;;
  *) echo "eval_cost.sh: BACKEND must be eigen or onednn, not '$backend'" >&2; exit 2 ;;
esac
[[ $steps =~ ^[1-9][0-9]*$ ]] || { echo "eval_cost.sh: STEPS must be a positive integer, not '$steps'" >&2; exit 2; }
[[ $njobs == 1 || $njobs == 2 ]] || { echo "eval_cost.sh: JOBS must be 1 or 2, not '$njobs'" >&2; exit 2; }
command="TASKS='$tasks' BACKEND=$backend STEPS=$steps JOBS=$njobs bash scripts/eval_cost.sh"
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$tmp"' EXIT
out=tools/bench/results
mkdir -p "$out"
common=(--total-timesteps "$steps" --random-steps 1000 --learning-starts 1000 --backend "$backend" --quiet)

start() {  # start NAME PROGRAM ARGS...: one run into $tmp/NAME, at most $njobs at a time
  local name=$1 program=$2
  shift 2
  while (( $(jobs -rp | wc -l) >= njobs )); do wait -n || true; done
  "$bin/$program" "$@" "${common[@]}" --out "$tmp/$name" > "$tmp/$name.log" 2>&1 &
}
field() { sed -n "s/.*\"$2\": *\([-0-9.e+]*\).*/\1/p" "$tmp/$1/summary.json"; }

declare -A physics
for t in $tasks; do  # the physics rate first, alone on the machine
  physics[$t]=$("$bin/tasks" speed "$t" | sed -n 's/.*"steps_per_second":\([0-9.e+]*\).*/\1/p')
done
for t in $tasks; do
  start "ctd3_$t" ch09_conservative_td3 --preset ctd3 --task "$t"
  start "td3_$t" ch07_td3 --preset td3-2018 --task "$t"
  start "td3_noeval_$t" ch07_td3 --preset td3-2018 --task "$t" --eval-freq 1000000000
done
wait
for t in $tasks; do
  for run in ctd3_$t td3_$t td3_noeval_$t; do
    [[ -f $tmp/$run/summary.json ]] || { echo "eval_cost.sh: run $run failed:" >&2; tail -5 "$tmp/$run.log" >&2; exit 1; }
  done
done

{
  echo "# $command   ($(date -u +%Y-%m-%d), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), git $(git describe --always --dirty), backend $backend)"
  echo "# runs: (a) ch09_conservative_td3 --preset ctd3, (b) ch07_td3 --preset td3-2018, (c) (b) --eval-freq 1000000000;" \
       "each --task T ${common[*]}"
  printf '%-12s %9s %9s %9s %9s %9s | %7s %7s %7s | %7s %7s %10s %8s\n' task 'C-TD3' TD3 'TD3-noev' 'C/TD3' 'C/noev' \
         'ev%C' 'ev%TD3' 'ev%noev' 'C-ev-ep' 'mean-len' 'physics/s' 'ev/floor'
  for t in $tasks; do
    read -r ev_steps ev_episodes < <(awk -F, 'NR > 1 { s += $5; n++ } END { print s + 0, n + 0 }' "$tmp/ctd3_$t/evaluations.csv")
    awk -v t="$t" -v r9="$(field "ctd3_$t" steps_per_second)" -v r7="$(field "td3_$t" steps_per_second)" \
        -v r0="$(field "td3_noeval_$t" steps_per_second)" \
        -v e9="$(field "ctd3_$t" evaluation_seconds)" -v w9="$(field "ctd3_$t" wall_seconds)" \
        -v e7="$(field "td3_$t" evaluation_seconds)" -v w7="$(field "td3_$t" wall_seconds)" \
        -v e0="$(field "td3_noeval_$t" evaluation_seconds)" -v w0="$(field "td3_noeval_$t" wall_seconds)" \
        -v s="$ev_steps" -v n="$ev_episodes" -v p="${physics[$t]}" \
        'BEGIN { printf "%-12s %9.1f %9.1f %9.1f %9.3f %9.3f | %6.1f%% %6.1f%% %6.1f%% | %7d %7.1f %10.0f %8.2f\n",
                        t, r9, r7, r0, r9 / r7, r9 / r0, 100 * e9 / w9, 100 * e7 / w7, 100 * e0 / w0,
                        n, s / n, p, e9 / (s / p) }'
  done
  echo "# steps/s: summary.json's steps_per_second (training steps over wall time); C/TD3, C/noev: C-TD3's rate over (b)'s"
  echo "# and (c)'s; ev%: evaluation_seconds / wall_seconds; C-ev-ep, mean-len: C-TD3's evaluation episodes and their"
  echo "# mean length; physics/s: tasks speed T; ev/floor: C-TD3's evaluation_seconds / (its evaluation steps / physics/s)"
} | tee "$out/eval_cost_$backend.txt.tmp"
mv "$out/eval_cost_$backend.txt.tmp" "$out/eval_cost_$backend.txt"
