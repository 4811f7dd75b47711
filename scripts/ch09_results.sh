#!/usr/bin/env bash
# Chapter 09's results: Conservative TD3 (preset ctd3: the paper's settings on the td3-2018 base)
# against TD3 (td3-2018, evaluated as often, every 1,000 steps) on InvertedPendulum, seeds 1-5 x
# 100,000 steps. Runs go to runs/<algo>/InvertedPendulum/<preset>/seed<k>/, two at a time, and are
# resumable (run the script again after a kill). The results are copied to figures/data/ch09/ and
# plotted; the stability table is written to figures/data/ch09/table1.md.
# About an hour on a 2-core machine (a run takes 10-17 minutes, two at a time). SEEDS="1 2" and STEPS=30000
# give the main job's short version. `--collect-only` copies what has finished and plots, running nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/release/bin}  # RL_BIN: a copy of the binaries, so a rebuild cannot change a sweep midway
seeds=${SEEDS:-1 2 3 4 5}
steps=${STEPS:-100000}
runs=${RUNS:-runs}
data=${DATA:-figures/data}
one() {  # one EXE ALGO PRESET SEED FLAGS...
  local exe=$1 algo=$2 preset=$3 seed=$4; shift 4
  local out=$runs/$algo/InvertedPendulum/$preset/seed$seed
  # A seed whose results are already in DATA (committed) is not run again: same seed, same build,
  # same numbers. Delete DATA/ch09 to rerun everything.
  if [ -f "$data/ch09/$algo/InvertedPendulum/seed$seed/summary.json" ] && [ ! -d "$out" ]; then
    echo "$algo seed $seed: results already in $data/ch09, not run again"
    return 0
  fi
  if [ -f "$out/config.toml" ]; then
    "$bin/$exe" --out "$out" --resume --quiet
  else
    "$bin/$exe" --task InvertedPendulum --preset "$preset" --seed "$seed" --total-timesteps "$steps" "$@" --out "$out" --quiet
  fi
}
export -f one
export bin steps runs data
# --collect-only: copy the finished runs, make the table and the figure, run nothing (for a sweep
# that is still going, or was stopped).
if [ "${1:-}" != --collect-only ]; then
{
  for s in $seeds; do
    echo "ch09_conservative_td3 ctd3 ctd3 $s"
    echo "ch07_td3 td3 td3-2018 $s --eval-freq 1000"
  done
} | parallel --will-cite -j 2 --colsep ' ' --halt soon,fail=1 one {1} {2} {3} {4} {5} {6}
fi

for algo_preset in ctd3/ctd3 td3/td3-2018; do
  for run in "$runs"/${algo_preset%/*}/InvertedPendulum/${algo_preset#*/}/seed*; do
    [ -f "$run/summary.json" ] || continue  # an unfinished run is not copied
    dest=$data/ch09/${algo_preset%/*}/InvertedPendulum/$(basename "$run")
    rm -rf "$dest" && mkdir -p "$dest"
    cp "$run"/*.csv "$run"/config.toml "$run"/config.json "$run"/summary.json "$dest"/
  done
done
bash scripts/stability_table.sh "$data/ch09" > "$data/ch09/table1.md.tmp" && mv "$data/ch09/table1.md.tmp" "$data/ch09/table1.md"
cat "$data/ch09/table1.md"
if [ "$data" = figures/data ]; then bash scripts/figures.sh --plot-only --only ch09; fi
