#!/bin/bash
# Exports the complete runs of each experiment from ROOT (as `ch10_experiments export` does for a
# commit), collects them again in a scratch root, and compares every table, curve and results.json
# with ROOT's own results/ byte for byte (PNGs are not compared: their bytes depend on cairo and
# the fonts). Exit 77 (skipped) when ROOT has none of the sweeps.
#   tests/ch10/collect_same.sh CH10_EXPERIMENTS ROOT SCALE EXPERIMENT... (in the order of their `uses`)
set -euo pipefail
ch10=$1 root=$2 scale=$3
shift 3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
found=0
for e in "$@"; do
  [ -d "$root/$e/$scale" ] || continue
  found=1
  "$ch10" export "$e" --scale "$scale" --out "$root" --to "$scratch" > /dev/null
done
[ "$found" = 1 ] || { echo "no sweep of $* at scale $scale under $root: skipped"; exit 77; }
status=0
for e in "$@"; do
  [ -d "$root/$e/$scale" ] || continue
  "$ch10" collect "$e" --scale "$scale" --out "$scratch" > /dev/null
  if [ ! -d "$root/$e/$scale/results" ]; then
    echo "FAIL: $root/$e/$scale has runs but no results/ (run collect and commit it)"; status=1; continue
  fi
  (cd "$root/$e/$scale/results" && find . -type f ! -name '*.png' | sort) > "$scratch/want"
  (cd "$scratch/$e/$scale/results" && find . -type f ! -name '*.png' | sort) > "$scratch/got"
  if ! diff -u "$scratch/want" "$scratch/got"; then echo "FAIL: $e: other files"; status=1; fi
  while read -r f; do
    if ! cmp -s "$root/$e/$scale/results/$f" "$scratch/$e/$scale/results/$f"; then
      echo "FAIL: $e/$scale/results/$f differs from a new collection:"
      diff "$root/$e/$scale/results/$f" "$scratch/$e/$scale/results/$f" | head -5
      status=1
    fi
  done < "$scratch/want"
  [ "$status" = 0 ] && echo "$e at $scale: $(wc -l < "$scratch/want") files of results/ are the same bytes"
done
exit $status
