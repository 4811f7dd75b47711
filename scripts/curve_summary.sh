#!/usr/bin/env bash
# Per-seed numbers of learning runs, for the chapter texts: for each run folder given (or every
# seed<k> folder under a given folder), from evaluations.csv (the mean return per evaluation of the
# online actor, or of the target actor with --actor target) the final value, the best, the mean of the last 5 evaluations, and the first step
# whose mean reaches THRESHOLD (default 1000) and how many later evaluations fall below it again;
# from summary.json the steps per second.
#   bash scripts/curve_summary.sh [--threshold X] [--actor online|target] DIR...
set -euo pipefail
threshold=1000
actor=online
while [ $# -gt 0 ]; do
  case $1 in
    --threshold) threshold=$2; shift 2 ;;
    --actor) actor=$2; shift 2
      case $actor in online|target) ;; *) echo "curve_summary.sh: --actor $actor: allowed: online, target" >&2; exit 2 ;; esac ;;
    *) break ;;
  esac
done
echo "actor: $actor"
printf "%-60s %10s %10s %10s %12s %8s %10s\n" run final best last5 "first>=$threshold" "below" steps/s
for arg in "$@"; do
  if [ -f "$arg/evaluations.csv" ]; then runs=$arg; else runs=$(ls -d "$arg"/seed* 2>/dev/null || true); fi
  for run in $runs; do
    [ -f "$run/evaluations.csv" ] || { echo "$run: no evaluations.csv yet, skipped" >&2; continue; }
    awk -F, -v t="$threshold" -v run="$run" -v actor="$actor" '
      NR == 1 { for (i = 1; i <= NF; i++) idx[$i] = i; next }
      $(idx["actor"]) == actor { s[$(idx["step"])] += $(idx["return"]); n[$(idx["step"])]++ }
      END {
        k = 0; for (x in s) steps[++k] = x + 0
        for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (steps[j] < steps[i]) { tmp = steps[i]; steps[i] = steps[j]; steps[j] = tmp }
        best = -1e300; first = "never"; below = 0
        for (i = 1; i <= k; i++) {
          m = s[steps[i]] / n[steps[i]]; if (m > best) best = m
          if (first != "never" && m < t) below++
          if (first == "never" && m >= t) first = steps[i]
        }
        last5 = 0; c = 0; for (i = k; i >= 1 && c < 5; i--) { last5 += s[steps[i]] / n[steps[i]]; c++ }
        printf "%-60s %10.1f %10.1f %10.1f %12s %8d", run, s[steps[k]] / n[steps[k]], best, last5 / c, first, below
      }' "$run/evaluations.csv"
    sps=$(sed -n 's/.*"steps_per_second": *\([0-9.e+]*\).*/\1/p' "$run/summary.json" 2>/dev/null || true)
    printf " %10.1f\n" "${sps:-0}"
  done
done
