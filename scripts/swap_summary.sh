#!/usr/bin/env bash
# Per run of Conservative TD3: how many swap tests, swaps and parameter-noise escapes, and at which
# steps, from swaps.csv (columns by name, INTERFACES.md plus `escape`). For the chapter texts.
#   bash scripts/swap_summary.sh DIR...   (a run folder, or a folder of seed<k> run folders)
set -euo pipefail
for arg in "$@"; do
  if [ -f "$arg/swaps.csv" ]; then runs=$arg; else runs=$(ls -d "$arg"/seed* 2>/dev/null || true); fi
  [ -n "$runs" ] || { echo "swap_summary.sh: $arg: no swaps.csv there or in its seed folders" >&2; exit 2; }
  for run in $runs; do
    awk -F, -v run="$run" '
      NR == 1 { for (i = 1; i <= NF; i++) idx[$i] = i; next }
      { tests++
        if ($(idx["swap"]) == 1) { swaps++; swap_steps = swap_steps " " $(idx["step"]) }
        if ($(idx["escape"]) == 1) { escapes++; escape_steps = escape_steps " " $(idx["step"]) } }
      END { printf "%s: %d tests, %d swaps (at%s), %d escapes (at%s)\n", run, tests, swaps, swap_steps, escapes, escape_steps }
    ' "$run/swaps.csv"
  done
done
