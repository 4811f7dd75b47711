#!/usr/bin/env bash
# Chapter 05's results: random-policy baselines of the six tasks (200 episodes each) and the
# wrapper's speed against a raw mj_step loop. Writes figures/data/ch05/. Run from the project root
# after a release build (bash scripts/main.sh builds one).
set -euo pipefail
bin=build/release/bin
dest=figures/data/ch05
mkdir -p "$dest"
rm -rf "$dest/random"
"$bin/ch05_mujoco_tasks" --episodes 200 --seed 1 --out "$dest/random" --quiet
tmp=$(mktemp)
for task in Hopper Walker2d HalfCheetah Ant InvertedPendulum InvertedDoublePendulum; do
  "$bin/tasks" speed "$task" --seconds 3 >> "$tmp"
done
mv "$tmp" "$dest/speed.jsonl"
cat "$dest/speed.jsonl"
