#!/usr/bin/env bash
# Do two builds write the same learning outputs? Runs a short run of each chapter executable with
# each build's binaries, on this machine and one thread, and compares every CSV file and final network
# file byte for byte; then chapter 10's figure3 experiment at smoke scale: its runs' CSV and network
# files (and, as a note, results.json). A file the after build no longer writes, or a run that fails,
# is a difference; a file only the after build writes is named.
# For a change that must keep the bits (a refactoring; the golden test is the committed guard).
#   bash scripts/compare_builds.sh BEFORE_BIN AFTER_BIN [SCRATCH]
# BEFORE_BIN and AFTER_BIN are bin/ folders of two builds of the same preset (for example a
# worktree of the older commit built with `cmake --preset portable`). A chapter missing from one of
# them is reported and skipped. Prints one line per run and a total; exit 1 if any run differs or fails.
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: bash scripts/compare_builds.sh BEFORE_BIN AFTER_BIN [SCRATCH]" >&2
  exit 2
fi
before=$1 after=$2 scratch=${3:-$(mktemp -d)}
for b in "$before" "$after"; do
  [ -d "$b" ] || { echo "compare_builds: $b is not a folder; allowed: a build's bin/ folder" >&2; exit 2; }
done
mkdir -p "$scratch"

short_loop=(--total-timesteps 2000 --random-steps 300 --learning-starts 300 --eval-freq 500 --eval-episodes 2
            --hidden 32,32 --batch-size 32 --checkpoint-freq 700)
runs=(
  "ch01_value_iteration|--init random --seed 3"
  "ch02_policy_iteration|"
  "ch03_neural_networks|--steps 300"
  "ch04_dqn|--total-timesteps 3000 --learning-starts 500 --eval-freq 1000 --eval-episodes 5 --prioritized"
  "ch05_mujoco_tasks|--episodes 3"
  "ch06_ddpg|--task Hopper ${short_loop[*]}"
  "ch07_td3|--task Hopper ${short_loop[*]}"
  "ch07_td3|--task Ant --preset td3-2018 ${short_loop[*]}"
  "ch08_random_walk|--steps 20000"
  "ch09_conservative_td3|--task InvertedPendulum ${short_loop[*]} --swap-start 1000 --max-steps-without-swap 1000"
  "ch09_conservative_td3|--task Hopper ${short_loop[*]} --swap-start 1000 --trust-region 0.5 --collect alternate-step"
)

compared=0 differ=0 skipped=0 k=0
# The learning outputs in a run folder, relative to it: CSV and network files, not checkpoints, not
# chapter 10's collected results. Nothing if the folder is missing.
outputs() {
  [ -d "$1" ] || return 0
  (cd "$1" && find . -type f \( -name '*.csv' -o -name '*.bin' \) -not -path '*/checkpoints/*' \
     -not -path '*/results/*' | sed 's|^\./||' | sort)
}
# The outputs of two run folders: "same (N files)", or which differ or are missing from the after
# side. Files only the after build writes (a new output) are named, not counted as a difference.
compare_folders() {
  local a=$1 b=$2 files=0 bad="" new="" rel
  while IFS= read -r rel; do
    files=$((files + 1))
    if [ ! -e "$b/$rel" ]; then bad="$bad $rel(only before)"; elif ! cmp -s "$a/$rel" "$b/$rel"; then bad="$bad $rel"; fi
  done < <(outputs "$a")
  while IFS= read -r rel; do
    [ -e "$a/$rel" ] || new="$new $rel"
  done < <(outputs "$b")
  [ $files -gt 0 ] || bad="$bad (no CSV or network file)"
  [ -z "$new" ] || new="; new in the after build, not compared:$new"
  if [ -n "$bad" ]; then echo "differ:$bad$new"; else echo "same ($files CSV and network files$new)"; fi
}
# Runs one program with each build into $scratch/NAME.before and .after; prints one line.
run_both() {
  local name=$1 exe=$2 side bin result
  shift 2
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    rm -rf "${scratch:?}/$name.$side"
    if ! "$bin/$exe" "$@" --out "$scratch/$name.$side" > "$scratch/$name.$side.log" 2>&1; then
      echo "FAILED  $exe $* with the $side build (see $scratch/$name.$side.log)"
      compared=$((compared + 1)) differ=$((differ + 1))
      return
    fi
  done
  result=$(compare_folders "$scratch/$name.before" "$scratch/$name.after")
  compared=$((compared + 1))
  case $result in
    same*) echo "same    $exe $* ${result#same }" ;;
    *) echo "DIFFER  $exe $* ${result#differ}"; differ=$((differ + 1)) ;;
  esac
}

for entry in "${runs[@]}"; do
  exe=${entry%%|*} args=${entry#*|}
  k=$((k + 1))
  if [ ! -x "$before/$exe" ] || [ ! -x "$after/$exe" ]; then
    echo "skip    $exe (not built in both)"
    skipped=$((skipped + 1))
    continue
  fi
  # shellcheck disable=SC2086  # args is a list of flags
  run_both "$k" "$exe" $args --quiet
done

# Chapter 10: the figure3 experiment at smoke scale (24 short runs), each build running its own chapter
# binaries; every run's CSV files must be the same bytes.
if [ -x "$before/ch10_experiments" ] && [ -x "$after/ch10_experiments" ]; then
  run_both ch10 ch10_experiments run figure3 --scale smoke --jobs 1
  # What collect made of them: the same unless collect's code or the experiment file changed.
  results=figure3/smoke/results/results.json
  if [ ! -e "$scratch/ch10.before/$results" ] || [ ! -e "$scratch/ch10.after/$results" ]; then
    echo "        and no results.json on one side"
  elif cmp -s "$scratch/ch10.before/$results" "$scratch/ch10.after/$results"; then
    echo "        and the same results.json"
  else
    echo "        but another results.json: collect or figure3.toml differ between the builds (not a learning output)"
  fi
else
  echo "skip    ch10_experiments (not built in both)"
  skipped=$((skipped + 1))
fi
echo "compare_builds: $compared runs compared, $differ differ, $skipped skipped"
[ $differ -eq 0 ]
