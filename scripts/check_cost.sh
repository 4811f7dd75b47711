#!/usr/bin/env bash
# What the divergence checks cost (--check-finite: every observation, the critic loss, both actors'
# parameters before each evaluation): the same TD3 run with and without them, alternated PAIRS
# times so that a change in the machine's load falls on both, and the ratio of the median steps
# per second. The outputs must be the same bytes (the checks only read).
# Usage: RL_BIN=build/portable/bin bash scripts/check_cost.sh   (PAIRS=3, STEPS=5000, TASK=Hopper)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/portable/bin}
pairs=${PAIRS:-3}
steps=${STEPS:-5000}
task=${TASK:-Hopper}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # run NAME FLAG
  "$bin/ch07_td3" --preset td3-2018 --task "$task" --total-timesteps "$steps" --random-steps 1000 \
    --learning-starts 1000 --eval-freq 1000 --eval-episodes 2 "$2" --out "$work/$1" --quiet > /dev/null
  grep -o '"steps_per_second": *[0-9.e+-]*' "$work/$1/summary.json" | sed 's/.*: *//'
}
on=() off=()
for k in $(seq "$pairs"); do
  on+=("$(run on$k --check-finite)")
  off+=("$(run off$k --no-check-finite)")
  cmp -s "$work/on$k/episodes.csv" "$work/off$k/episodes.csv" && cmp -s "$work/on$k/losses.csv" "$work/off$k/losses.csv" ||
    { echo "the outputs differ with and without the checks" >&2; exit 1; }
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
m_on=$(median "${on[@]}") m_off=$(median "${off[@]}")
echo "with checks:    ${on[*]} steps/s (median $m_on)"
echo "without checks: ${off[*]} steps/s (median $m_off)"
awk -v a="$m_on" -v b="$m_off" 'BEGIN {printf "with / without: %.3f (same outputs, byte for byte)\n", a / b}'
