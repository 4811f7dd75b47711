#!/bin/bash
# The chapters' GIFs (figures/gif/), made with `play` (docs/interfaces.md, "play").
#   bash figures/gifs.sh [ch05|ch07|ch09|all] [BUILD_DIR] [SCRATCH_DIR]
# BUILD_DIR defaults to build/portable, SCRATCH_DIR (the reruns' folders) to runs/gifs. Beside each
# GIF, its .json is play's output line: the frames, and each episode's return and length per panel.
#
# ch05: a uniform random policy on each of the six tasks (seconds).
# ch07, ch09: the actors of committed runs. The runs are made again from their committed
# config.toml with the same build (ch07: InvertedPendulum seed 1, 4 minutes, and Hopper seed 1,
# about 30; ch09: InvertedPendulum seed 1 with --save-actors-at 22000, about 6, on one core). Each
# rerun must write the committed CSV files byte for byte, or the script stops: then the actors
# shown are those of the committed runs, at the moments the chapters' figures show.
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all} bin=${2:-build/portable}/bin scratch=${3:-runs/gifs}
out=figures/gif
mkdir -p "$out" "$scratch"
# play ... --gif FILE.gif: the GIF, and play's JSON line (frames, each episode's return) in FILE.json
play() { local gif=${*: -1}; "$bin/play" --width 240 --height 180 "$@" > "${gif%.gif}.json"; }

# The committed run DATA, made again in DIR with the program and extra flags; its CSVs compared.
rerun() {  # program data dir [flags...]
  local program=$1 data=$2 dir=$3
  shift 3
  [ -f "$dir/summary.json" ] || "$bin/$program" --config "$data/config.toml" --out "$dir" --quiet "$@" > /dev/null
  for f in "$data"/*.csv; do
    cmp -s "$f" "$dir/$(basename "$f")" || { echo "gifs.sh: $dir/$(basename "$f") differs from $f: not the committed run" >&2; exit 1; }
  done
}

if [ "$which" = ch05 ] || [ "$which" = all ]; then
  for task in Hopper Walker2d HalfCheetah Ant InvertedPendulum InvertedDoublePendulum; do
    play --task $task --random --episodes 3 --max-frames 60 --gif "$out/ch05_random_$task.gif"
  done
fi
if [ "$which" = ch07 ] || [ "$which" = all ]; then
  for task in InvertedPendulum Hopper; do
    rerun ch07_td3 figures/data/ch07/td3/$task/seed1 "$scratch/ch07_${task}_seed1"
  done
  play --task InvertedPendulum --actor "$scratch/ch07_InvertedPendulum_seed1/actor.bin" --max-frames 75 \
    --gif "$out/ch07_td3_InvertedPendulum.gif"
  play --task Hopper --actor "$scratch/ch07_Hopper_seed1/actor.bin" --max-frames 75 --gif "$out/ch07_td3_Hopper.gif"
fi
if [ "$which" = ch09 ] || [ "$which" = all ]; then
  run=$scratch/ch09_InvertedPendulum_seed1
  rerun ch09_conservative_td3 figures/data/ch09/ctd3/InvertedPendulum/seed1 "$run" --save-actors-at 22000
  play --task InvertedPendulum --actor "$run/actors/step_22000/actor.bin" --actor "$run/actors/step_22000/actor_target.bin" \
    --seed 2 --every 2 --max-frames 110 --gif "$out/ch09_online_target_step22000.gif"
fi
ls -l "$out"
