#!/usr/bin/env bash
# Chapter 09's question about the parameter-noise escape: C-TD3 (preset ctd3) without it
# (--max-steps-without-swap 0), seeds 1-5 x 100,000 steps on InvertedPendulum, everything else as in
# scripts/ch09_results.sh. Runs go to runs/ctd3/InvertedPendulum/ctd3-no-escape/seed<k>/, two at a
# time, resumable (run the script again after a kill); the finished runs are copied to
# figures/data/ch09/ctd3-no-escape/ and the stability table is rewritten (it has a row per folder).
# About 35 minutes on a 2-core machine (runs of about 10 minutes, two at a time). SEEDS, STEPS, RL_BIN as in ch09_results.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/release/bin}
seeds=${SEEDS:-1 2 3 4 5}
steps=${STEPS:-100000}
data=figures/data/ch09/ctd3-no-escape/InvertedPendulum
one() {  # one SEED
  local out=runs/ctd3/InvertedPendulum/ctd3-no-escape/seed$1
  if [ -f "$data/seed$1/summary.json" ] && [ ! -d "$out" ]; then
    echo "seed $1: results already in $data, not run again"; return 0
  fi
  if [ -f "$out/config.toml" ]; then
    "$bin/ch09_conservative_td3" --out "$out" --resume --quiet
  else
    "$bin/ch09_conservative_td3" --task InvertedPendulum --preset ctd3 --max-steps-without-swap 0 --seed "$1" \
      --total-timesteps "$steps" --out "$out" --quiet
  fi
}
export -f one
export bin steps data
if [ "${1:-}" != --collect-only ]; then
  printf '%s\n' $seeds | parallel --will-cite -j 2 --halt soon,fail=1 one {}
fi
for run in runs/ctd3/InvertedPendulum/ctd3-no-escape/seed*; do
  [ -f "$run/summary.json" ] || continue
  dest=$data/$(basename "$run")
  rm -rf "$dest" && mkdir -p "$dest"
  cp "$run"/*.csv "$run"/config.toml "$run"/config.json "$run"/summary.json "$dest"/
done
bash scripts/stability_table.sh figures/data/ch09 > figures/data/ch09/table1.md.tmp && mv figures/data/ch09/table1.md.tmp figures/data/ch09/table1.md
cat figures/data/ch09/table1.md
bash scripts/figures.sh --plot-only --only ch09
