#!/usr/bin/env bash
# Chapter 09's results on InvertedPendulum, seeds 1-5 x 100,000 steps, one folder per variant:
#   ctd3            Conservative TD3, preset ctd3 (the paper's settings on the td3-2018 base)
#   td3             TD3, td3-2018, evaluated as often (every 1,000 steps)
#   ctd3-no-escape  ctd3 without the parameter-noise escape (--max-steps-without-swap 0)
# VARIANTS picks them (default "ctd3 td3"; VARIANTS=ctd3-no-escape for the escape's question).
# Runs go to runs/<algo>/InvertedPendulum/<folder>/seed<k>/, two at a time, and are resumable (run
# the script again after a kill). Finished runs are copied to figures/data/ch09/<variant>/ and
# plotted; the stability table (a row per variant folder there) goes to figures/data/ch09/table1.md.
# A run takes 4-12 minutes here (oneDNN, portable build), two at a time: about 40 minutes for ctd3
# and td3, 20 for ctd3-no-escape. SEEDS="1 2" and STEPS=30000 give the main job's short version. `--collect-only`
# copies what has finished and plots, running nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/release/bin}  # RL_BIN: a copy of the binaries, so a rebuild cannot change a sweep midway
case "${BACKEND:-}" in  # BACKEND=eigen|onednn: --backend for every new run (a resumed run keeps its own)
  "") nn_flags="" ;;
  eigen | onednn) nn_flags="--backend $BACKEND" ;;
  *) echo "$(basename "$0"): BACKEND is '$BACKEND'; allowed: eigen, onednn" >&2; exit 2 ;;
esac
seeds=${SEEDS:-1 2 3 4 5}
steps=${STEPS:-100000}
runs=${RUNS:-runs}
data=${DATA:-figures/data}
variants=${VARIANTS:-ctd3 td3}
variant() {  # variant NAME: prints "EXE ALGO FOLDER FLAGS..."
  case $1 in
    ctd3) echo "ch09_conservative_td3 ctd3 ctd3 --preset ctd3" ;;
    td3) echo "ch07_td3 td3 td3-2018 --preset td3-2018 --eval-freq 1000" ;;
    ctd3-no-escape) echo "ch09_conservative_td3 ctd3 ctd3-no-escape --preset ctd3 --max-steps-without-swap 0" ;;
    *) echo "ch09_results.sh: VARIANTS: unknown variant $1; allowed: ctd3, td3, ctd3-no-escape" >&2; return 2 ;;
  esac
}
run_dir() {  # run_dir NAME SEED
  local spec exe algo folder; spec=$(variant "$1"); read -r exe algo folder _ <<< "$spec"
  echo "$runs/$algo/InvertedPendulum/$folder/seed$2"
}
one() {  # one NAME SEED
  local spec exe algo folder flags out
  spec=$(variant "$1"); read -r exe algo folder flags <<< "$spec"
  out=$(run_dir "$1" "$2")
  # A seed whose results are already in DATA (committed) is not run again: same seed, same build,
  # same numbers. Delete DATA/ch09/<variant> to rerun it.
  if [ -f "$data/ch09/$1/InvertedPendulum/seed$2/summary.json" ] && [ ! -d "$out" ]; then
    echo "$1 seed $2: results already in $data/ch09, not run again"
    return 0
  fi
  if [ -f "$out/config.toml" ]; then
    "$bin/$exe" --out "$out" --resume --quiet
  else
    # shellcheck disable=SC2086  # flags: several words
    "$bin/$exe" --task InvertedPendulum $flags --seed "$2" --total-timesteps "$steps" $nn_flags --out "$out" --quiet
  fi
}
export -f variant run_dir one
export bin steps runs data nn_flags
for v in $variants; do variant "$v" > /dev/null; done  # refuse an unknown name before running anything
# --collect-only: copy the finished runs, make the table and the figure, run nothing (for a sweep
# that is still going, or was stopped).
if [ "${1:-}" != --collect-only ]; then
  for s in $seeds; do for v in $variants; do echo "$v $s"; done; done |
    parallel --will-cite -j 2 --colsep ' ' --halt soon,fail=1 one {1} {2}
fi

for v in $variants; do
  for run in "$(dirname "$(run_dir "$v" 1)")"/seed*; do
    [ -f "$run/summary.json" ] || continue  # an unfinished run is not copied
    dest=$data/ch09/$v/InvertedPendulum/$(basename "$run")
    rm -rf "$dest" && mkdir -p "$dest"
    cp "$run"/*.csv "$run"/config.toml "$run"/config.json "$run"/summary.json "$dest"/
  done
done
bash scripts/stability_table.sh "$data/ch09" > "$data/ch09/table1.md.tmp" && mv "$data/ch09/table1.md.tmp" "$data/ch09/table1.md"
cat "$data/ch09/table1.md"
if [ "$data" = figures/data ]; then bash scripts/figures.sh --plot-only --only ch09; fi
