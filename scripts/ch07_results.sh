#!/usr/bin/env bash
# The learning runs of chapters 06 and 07 and the paper's Figure 1:
#   TD3 on Hopper, seeds 1-2 x 300,000 steps; TD3 and DDPG on InvertedPendulum, seeds 1-5 x 100,000.
# Runs go to runs/<algo>/<task>/<preset>/seed<k>/ (two at a time, GNU parallel) and are resumable:
# run the script again after a kill and each unfinished run continues from its latest checkpoint,
# a finished one is skipped. The results (CSV files, config, summary; no checkpoints) are then
# copied to figures/data/ch07/ and figures/data/ch06/, and the figures plotted.
# About 1 hour on a 2-core machine; HOPPER_STEPS=... and SEEDS_HOPPER="1 2 3" change the Hopper part.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/release/bin}  # RL_BIN: a copy of the binaries, so a rebuild cannot change a sweep midway
case "${BACKEND:-}" in  # BACKEND=eigen|onednn: --backend for every new run (a resumed run keeps its own)
  "") nn_flags="" ;;
  eigen | onednn) nn_flags="--backend $BACKEND" ;;
  *) echo "$(basename "$0"): BACKEND is '$BACKEND'; allowed: eigen, onednn" >&2; exit 2 ;;
esac
hopper_steps=${HOPPER_STEPS:-300000}
seeds_hopper=${SEEDS_HOPPER:-1 2}
one() {  # one EXE ALGO TASK PRESET SEED STEPS
  local exe=$1 algo=$2 task=$3 preset=$4 seed=$5 steps=$6
  local out=runs/$algo/$task/$preset/seed$seed
  if [ -f "$out/config.toml" ]; then
    "$bin/$exe" --out "$out" --resume --quiet
  else
    # shellcheck disable=SC2086  # nn_flags: none or two words
    "$bin/$exe" --task "$task" --preset "$preset" --seed "$seed" --total-timesteps "$steps" $nn_flags --out "$out" --quiet
  fi
}
export -f one
export bin nn_flags
{
  for s in $seeds_hopper; do echo "ch07_td3 td3 Hopper td3-current $s $hopper_steps"; done
  for s in 1 2 3 4 5; do echo "ch07_td3 td3 InvertedPendulum td3-current $s 100000"; done
  for s in 1 2 3 4 5; do echo "ch06_ddpg ddpg InvertedPendulum our-ddpg $s 100000"; done
} | parallel --will-cite -j 2 --colsep ' ' --halt soon,fail=1 one {1} {2} {3} {4} {5} {6}

copy() {  # copy ALGO TASK PRESET CHAPTER
  for run in runs/$1/$2/$3/seed*; do
    [ -f "$run/summary.json" ] || continue
    local dest=figures/data/$4/$1/$2/$(basename "$run")
    rm -rf "$dest" && mkdir -p "$dest"
    cp "$run"/*.csv "$run"/config.toml "$run"/config.json "$run"/summary.json "$dest"/
  done
}
copy td3 Hopper td3-current ch07
copy td3 InvertedPendulum td3-current ch07
copy ddpg InvertedPendulum our-ddpg ch06
bash scripts/figures.sh --plot-only --only ch07
bash scripts/figures.sh --plot-only --only ch06
