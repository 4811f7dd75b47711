#!/usr/bin/env bash
# The README's main command: installs what is missing, builds the portable preset, and runs the
# main job: a short Conservative TD3 against TD3 comparison on InvertedPendulum (2 seeds x 30,000
# steps per algorithm, two runs at a time), its figure (the paper's Figure 3 panel) and stability
# table, plus the quick figures of chapters 01-03 and 08. The full-length version of the
# comparison is scripts/ch09_results.sh; DQN's ten runs are scripts/ch04_results.sh.
# Output: runs/main/ (replaced on every run of this script):
#   runs/main/data/<run>/  the run folders (config.toml reproduces each run)
#   runs/main/png/         the figures; runs/main/data/ch09/table1.md the stability table
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup
# The portable build, as the committed results were made: for x86-64-v4 (AVX-512) where the CPU has
# it, else x86-64-v3 (then the runs round differently from the committed data; see README.md).
cmake --preset portable -DRL_PORTABLE="$(bash scripts/portable_level.sh)"
# Only what the main job runs (the test command, scripts/test.sh, builds and runs everything).
cmake --build --preset portable --target ch01_value_iteration ch02_policy_iteration ch03_neural_networks \
  ch07_td3 ch08_random_walk ch09_conservative_td3
export RL_BIN=build/portable/bin
rm -rf runs/main
mkdir -p runs/main/png
for chapter in ch01 ch02 ch03 ch08; do bash scripts/figures.sh --only "$chapter" runs/main > /dev/null; done
SEEDS="1 2" STEPS=30000 RUNS=runs/main/runs DATA=runs/main/data bash scripts/ch09_results.sh
gnuplot -e "data='runs/main/data'; out='runs/main/png'; name='main_ctd3_vs_td3'" figures/ch09_figure3.gp
echo
cat runs/main/data/ch02_pi.log runs/main/data/ch08.log
echo
echo "scripts/main.sh: done; figures in runs/main/png/ (main_ctd3_vs_td3.png: C-TD3 vs TD3), run folders in runs/main/data/"
