#!/usr/bin/env bash
# Regenerates the figures: runs each chapter's figure configuration into DEST/data/<run>/, then
# plots every figures/*.gp script into DEST/png/. DEST defaults to figures/ (the committed copies).
#   bash scripts/figures.sh [DEST]            # needs a build: cmake --preset release && cmake --build --preset release
#   bash scripts/figures.sh --only ch04 [DEST] # one chapter's runs and figures
#   bash scripts/figures.sh --plot-only       # re-plot the committed data in figures/data only
# RL_BIN=DIR takes the executables from DIR (a copy, so a rebuild cannot change the runs midway);
# BACKEND=eigen|onednn adds --backend to the runs that train networks (chapters 03 and 04).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${RL_BIN:-build/release/bin}
nn_flags=""
case "${BACKEND:-}" in
  "") ;;
  eigen | onednn) nn_flags="--backend $BACKEND" ;;
  *) echo "scripts/figures.sh: BACKEND is '$BACKEND'; allowed: eigen, onednn" >&2; exit 2 ;;
esac
plot_only=0
only=""
dest=figures
while [ $# -gt 0 ]; do
  case "$1" in
    --plot-only) plot_only=1 ;;
    --only) only=${2:?--only needs a chapter, e.g. ch04}; shift ;;
    -*) echo "scripts/figures.sh: unknown option $1 (allowed: --plot-only, --only chNN)" >&2; exit 2 ;;
    *) dest="$1" ;;
  esac
  shift
done
data="$dest/data"
mkdir -p "$data" "$dest/png"
want() { [ -z "$only" ] || [ "$only" = "$1" ]; }

if [ "$plot_only" -eq 0 ]; then
  # The runs behind the figures. Each run folder is replaced: these are the figures' own data.
  run() {  # run NAME EXECUTABLE FLAGS...
    local name=$1 exe=$2; shift 2
    rm -rf "${data:?}/$name"
    mkdir -p "$(dirname "$data/$name")"
    echo "+ $exe $* --out $data/$name"
    "$bin/$exe" "$@" --out "$data/$name" --quiet > "$data/$name.log"
  }
  if want ch01; then
    run ch01_vi ch01_value_iteration --task FrozenLake8x8 --gamma 0.99 --epsilon 1e-10
  fi
  if want ch02; then
    run ch02_pi ch02_policy_iteration --task FrozenLake8x8 --gamma 0.9 --api-epsilons 0.001,0.003,0.01,0.03,0.1 \
        --api-iterations 40
  fi
  if want ch03; then
    # shellcheck disable=SC2086  # nn_flags: none or two words
    run ch03_nn ch03_neural_networks $nn_flags
  fi
  if want ch08; then
    run ch08 ch08_random_walk
  fi
  if want ch04; then
    # DQN on CartPole-v1 with the defaults, seeds 1-5, uniform and prioritized replay: two at a time.
    export -f run
    export bin data
    parallel --will-cite -j 2 --halt now,fail=1 run ch04/uniform/seed{} ch04_dqn --seed {} $nn_flags ::: 1 2 3 4 5
    parallel --will-cite -j 2 --halt now,fail=1 run ch04/prioritized/seed{} ch04_dqn --prioritized --seed {} $nn_flags \
      ::: 1 2 3 4 5
    cat "$data"/ch04/uniform/seed*.log "$data"/ch04/prioritized/seed*.log
  fi
fi

for script in figures/*.gp; do
  name=$(basename "$script" .gp)
  [ "$name" = style ] && continue
  case $name in ch10_*) continue ;; esac  # drawn by `ch10_experiments collect` from a sweep's results/
  want "${name%%_*}" || continue
  echo "+ gnuplot $script -> $dest/png/"
  gnuplot -e "data='$data'; out='$dest/png'" "$script"
done
# Chapter 09's second figure: C-TD3 with and without its escape, when its runs exist (VARIANTS=ctd3-no-escape bash scripts/ch09_results.sh).
if want ch09 && [ -d "$data/ch09/ctd3-no-escape" ]; then
  echo "+ gnuplot figures/ch09_figure3.gp (algos: ctd3 ctd3-no-escape) -> $dest/png/"
  gnuplot -e "data='$data'; out='$dest/png'; name='ch09_no_escape'; algos='ctd3 ctd3-no-escape'" figures/ch09_figure3.gp
fi
# The diagrams (chapters 04, 07, 09, and chapter 10's Figure 2, the method's), from their Graphviz sources.
for source in figures/*.dot; do
  name=$(basename "$source" .dot)
  want "${name%%_*}" || continue
  echo "+ dot $source -> $dest/png/$name.png"
  dot -Tpng "$source" -o "$dest/png/$name.png"
done
echo "figures in $dest/png/"
