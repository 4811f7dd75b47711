#!/usr/bin/env bash
# Do two builds write the same learning outputs? Runs a short run of each chapter executable with
# each build's binaries, on this machine and one thread, and compares every CSV file byte for byte;
# then chapter 10's figure3 experiment at smoke scale: its runs' CSV files (and, as a note, results.json).
# For a change that must keep the bits (a refactoring; the golden test is the committed guard).
#   bash scripts/compare_builds.sh BEFORE_BIN AFTER_BIN [SCRATCH]
# BEFORE_BIN and AFTER_BIN are bin/ folders of two builds of the same preset (for example a
# worktree of the older commit built with `cmake --preset portable`). A chapter missing from one of
# them is reported and skipped. Prints one line per run and a total; exit 1 if any CSV differs.
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: bash scripts/compare_builds.sh BEFORE_BIN AFTER_BIN [SCRATCH]" >&2
  exit 2
fi
before=$1 after=$2 scratch=${3:-$(mktemp -d)}
for b in "$before" "$after"; do
  [ -d "$b" ] || { echo "compare_builds: $b is not a folder; allowed: a build's bin/ folder" >&2; exit 2; }
done
mkdir -p "$scratch"

short_loop=(--total-timesteps 2000 --random-steps 300 --learning-starts 300 --eval-freq 500 --eval-episodes 2
            --hidden 32,32 --batch-size 32 --checkpoint-freq 700)
runs=(
  "ch01_value_iteration|--init random --seed 3"
  "ch02_policy_iteration|"
  "ch03_neural_networks|--steps 300"
  "ch04_dqn|--total-timesteps 3000 --learning-starts 500 --eval-freq 1000 --eval-episodes 5 --prioritized"
  "ch05_mujoco_tasks|--episodes 3"
  "ch06_ddpg|--task Hopper ${short_loop[*]}"
  "ch07_td3|--task Hopper ${short_loop[*]}"
  "ch07_td3|--task Ant --preset td3-2018 ${short_loop[*]}"
  "ch08_random_walk|--steps 20000"
  "ch09_conservative_td3|--task InvertedPendulum ${short_loop[*]} --swap-start 1000 --max-steps-without-swap 1000"
  "ch09_conservative_td3|--task Hopper ${short_loop[*]} --swap-start 1000 --trust-region 0.5 --collect alternate-step"
)

compared=0 differ=0 skipped=0 k=0
for entry in "${runs[@]}"; do
  exe=${entry%%|*} args=${entry#*|}
  k=$((k + 1))
  if [ ! -x "$before/$exe" ] || [ ! -x "$after/$exe" ]; then
    echo "skip    $exe (not built in both)"
    skipped=$((skipped + 1))
    continue
  fi
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    rm -rf "$scratch/$k.$side"
    # shellcheck disable=SC2086  # args is a list of flags
    "$bin/$exe" $args --out "$scratch/$k.$side" --quiet > /dev/null
  done
  files=0 bad=""
  for f in "$scratch/$k.before"/*.csv; do
    [ -e "$f" ] || continue
    files=$((files + 1))
    cmp -s "$f" "$scratch/$k.after/$(basename "$f")" || bad="$bad $(basename "$f")"
  done
  compared=$((compared + 1))
  if [ -n "$bad" ]; then
    differ=$((differ + 1))
    echo "DIFFER  $exe $args:$bad"
  else
    echo "same    $exe $args ($files CSV files)"
  fi
done
# Chapter 10: the figure3 experiment at smoke scale (24 short runs), each build running its own chapter
# binaries; every run's CSV files must be the same bytes.
if [ -x "$before/ch10_experiments" ] && [ -x "$after/ch10_experiments" ]; then
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    rm -rf "$scratch/ch10.$side"
    "$bin/ch10_experiments" run figure3 --scale smoke --jobs 1 --out "$scratch/ch10.$side" > /dev/null
  done
  files=0 bad=""
  while IFS= read -r f; do
    rel=${f#"$scratch/ch10.before/"}
    files=$((files + 1))
    cmp -s "$f" "$scratch/ch10.after/$rel" || bad="$bad $rel"
  done < <(find "$scratch/ch10.before/figure3" -name '*.csv' -not -path '*/results/*' | sort)
  compared=$((compared + 1))
  if [ -n "$bad" ]; then
    differ=$((differ + 1))
    echo "DIFFER  ch10_experiments run figure3 --scale smoke:$bad"
  else
    echo "same    ch10_experiments run figure3 --scale smoke ($files run CSV files)"
  fi
  # What collect made of them: the same unless collect's code or the experiment file changed.
  results=$scratch/ch10.before/figure3/smoke/results/results.json
  if cmp -s "$results" "$scratch/ch10.after/figure3/smoke/results/results.json"; then
    echo "        and the same results.json"
  else
    echo "        but another results.json: collect or figure3.toml differ between the builds (not a learning output)"
  fi
else
  echo "skip    ch10_experiments (not built in both)"
  skipped=$((skipped + 1))
fi
echo "compare_builds: $compared runs compared, $differ differ, $skipped skipped"
[ $differ -eq 0 ]
