#!/usr/bin/env bash
# Measures the throughput table behind `ch10_experiments plan --estimate` and writes it to
# chapters/10_experiments/throughput.toml: for each task and each network of the experiments
# (400-300 with batch 100: td3-2018 and ctd3; 256-256 with batch 256: td3-current), one short TD3
# run, two runs at a time as a sweep runs them, with the default backend:
#   train    = environment steps / (wall seconds - evaluation seconds)   (act, store, learn)
#   evaluate = evaluation steps (evaluations.csv's lengths) / evaluation seconds   (both actors, batched)
# Usage: RL_BIN=build/portable/bin bash scripts/throughput.sh   (STEPS=5000 by default; JOBS=2)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/portable/bin}
steps=${STEPS:-5000}
jobs=${JOBS:-2}
tasks=${TASKS:-Hopper Walker2d HalfCheetah Ant InvertedPendulum InvertedDoublePendulum}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
one() {  # one PRESET TASK
  "$bin/ch07_td3" --preset "$1" --task "$2" --total-timesteps "$steps" --random-steps 100 --learning-starts 100 \
    --eval-freq 1000 --eval-episodes 5 --out "$work/$1-$2" --quiet > /dev/null
}
export -f one
export bin steps work
for p in td3-2018 td3-current; do for t in $tasks; do echo "$p $t"; done; done |
  parallel --will-cite -j "$jobs" --colsep ' ' --halt now,fail=1 one {1} {2}
rate() {  # rate DIR: "TRAIN EVALUATE" from summary.json and the episode lengths of evaluations.csv
  python3 - "$1" << 'PY'
import csv, json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
eval_steps = sum(int(row["length"]) for row in csv.DictReader(open(sys.argv[1] + "/evaluations.csv")))
print(f"{s['environment_steps'] / (s['wall_seconds'] - s['evaluation_seconds']):.1f}",
      f"{eval_steps / s['evaluation_seconds']:.1f}")
PY
}
revision=$(git rev-parse --short HEAD)$(git diff --quiet || echo "-dirty")
backend=$(python3 -c "import json; print(json.load(open('$work/td3-2018-Hopper/config.json'))['nn']['backend'])")
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
out=chapters/10_experiments/throughput.toml
{
  echo "# Steps per second of one run while a second runs beside it, for ch10_experiments plan --estimate."
  echo "# Measured by: RL_BIN=$bin STEPS=$steps bash scripts/throughput.sh"
  echo "# ($(date -u +%Y-%m-%d), $cpu, git $revision, backend $backend, ${steps}-step runs of ch07_td3)"
  echo ""
  echo "# Training: environment steps / (wall - evaluation seconds), per network (hidden sizes / batch)."
  for p in td3-2018 td3-current; do
    [ $p = td3-2018 ] && key="400-300/100" || key="256-256/256"
    echo "[train.\"$key\"]"
    for t in $tasks; do read -r train _ <<< "$(rate "$work/$p-$t")"; echo "$t = $train"; done
    echo ""
  done
  echo "# Evaluation: evaluation steps / evaluation seconds (400-300 actors, 5 episodes per actor, batched)."
  echo "[evaluate]"
  for t in $tasks; do read -r _ ev <<< "$(rate "$work/td3-2018-$t")"; echo "$t = $ev"; done
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
