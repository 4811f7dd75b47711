#!/usr/bin/env bash
# Per run of Conservative TD3: how many swap tests, swaps and parameter-noise escapes, and at which
# steps, from swaps.csv (columns by name, docs/interfaces.md plus `escape`); and after each escape the
# online actor's mean return at the next evaluation (evaluations.csv), "-" when none followed.
# For the chapter texts.
#   bash scripts/swap_summary.sh DIR...   (a run folder, or a folder of seed<k> run folders)
set -euo pipefail
for arg in "$@"; do
  if [ -f "$arg/swaps.csv" ]; then runs=$arg; else runs=$(ls -d "$arg"/seed* 2>/dev/null || true); fi
  [ -n "$runs" ] || { echo "swap_summary.sh: $arg: no swaps.csv there or in its seed folders" >&2; exit 2; }
  for run in $runs; do
    awk -F, -v run="$run" '
      FNR == 1 { delete idx; for (i = 1; i <= NF; i++) idx[$i] = i; file++; next }
      file == 1 && $(idx["actor"]) == "online" { s[$(idx["step"]) + 0] += $(idx["return"]); c[$(idx["step"]) + 0]++ }
      file == 2 { tests++
        if ($(idx["swap"]) == 1) { swaps++; swap_steps = swap_steps " " $(idx["step"]) }
        if ($(idx["escape"]) == 1) escape[++escapes] = $(idx["step"]) + 0 }
      END {
        out = ""
        for (e = 1; e <= escapes; e++) {
          next_step = -1
          for (k in c) if (k + 0 > escape[e] && (next_step < 0 || k + 0 < next_step)) next_step = k + 0
          out = out sprintf(" %d (next online %s)", escape[e], next_step < 0 ? "-" : sprintf("%.1f", s[next_step] / c[next_step]))
        }
        printf "%s: %d tests, %d swaps (at%s), %d escapes (at%s)\n", run, tests, swaps, swap_steps, escapes, out
      }' "$run/evaluations.csv" "$run/swaps.csv"
  done
done
