#!/usr/bin/env bash
# Chapter 09's three pathologies of Conservative TD3, looked for in any run folders (chapter 10, Results):
#   the lock:    a test at a flat tie, both actors with the same score on every episode (std 0 both, equal
#                means): no online actor can win it, whatever it scores;
#   the escape:  (9.6) after max_steps_without_swap steps without a swap; the online actor's mean return at
#                the escape's evaluation and at the next one (the escape resets it to the target plus noise);
#   the early saturation: the online actor's best evaluation comes at or before the end of the random
#                phase (random_steps) and is never beaten later;
# and the mean evaluation of each actor over the run's second half (steps above total_timesteps / 2).
# Columns by name (swaps.csv, evaluations.csv, config.toml's random_steps and total_timesteps); one line per run,
# then one per DIR. A run without swaps.csv (TD3) counts no tests.
#   bash scripts/pathologies.sh DIR...   (a run folder, or a folder of seed<k> run folders)
set -euo pipefail
for arg in "$@"; do
  if [ -f "$arg/evaluations.csv" ]; then runs=$arg; else runs=$(ls -d "$arg"/seed* 2>/dev/null || true); fi
  [ -n "$runs" ] || { echo "pathologies.sh: $arg: no evaluations.csv there or in its seed folders" >&2; exit 2; }
  out=$(for run in $runs; do
    random_steps=$(awk -F' = ' '$1 == "random_steps" { print $2 }' "$run/config.toml")
    total=$(awk -F' = ' '$1 == "total_timesteps" { print $2 }' "$run/config.toml")
    [ -n "$random_steps" ] && [ -n "$total" ] ||
      { echo "pathologies.sh: $run/config.toml: no random_steps or total_timesteps" >&2; exit 2; }
    swaps=$run/swaps.csv
    [ -f "$swaps" ] || swaps=/dev/null
    awk -F, -v run="$run" -v random_steps="$random_steps" -v half="$((total / 2))" '
      FNR == 1 { delete idx; for (i = 1; i <= NF; i++) idx[$i] = i; file++; next }
      file == 1 && $(idx["step"]) + 0 > half { late[$(idx["actor"])] += $(idx["return"]); nlate[$(idx["actor"])]++ }
      file == 1 && $(idx["actor"]) == "online" { s[$(idx["step"]) + 0] += $(idx["return"]); c[$(idx["step"]) + 0]++ }
      file == 2 { tests++
        flat = $(idx["std_online"]) + 0 == 0 && $(idx["std_target"]) + 0 == 0 && $(idx["mean_online"]) == $(idx["mean_target"])
        if (flat) { ties++; if (first_tie == "") first_tie = $(idx["step"]) }
        if ($(idx["swap"]) == 1) swaps++
        if ($(idx["escape"]) == 1) { escape[++escapes] = $(idx["step"]) + 0; at_tie += flat } }
      END {
        best = -1e300
        for (k in c) { m = s[k] / c[k]; if (m > best || (m == best && k + 0 < best_step)) { best = m; best_step = k + 0 } }
        before = after = n = 0
        for (e = 1; e <= escapes; e++) {
          next_step = -1
          for (k in c) if (k + 0 > escape[e] && (next_step < 0 || k + 0 < next_step)) next_step = k + 0
          if (next_step < 0 || !(escape[e] in c)) continue
          before += s[escape[e]] / c[escape[e]]; after += s[next_step] / c[next_step]; n++
        }
        early = best_step <= random_steps
        printf "%s: %d tests, %d swaps; %d at a flat tie%s; %d escapes (%d at a flat tie)", run, tests, swaps, ties,
               (ties ? " (the first at " first_tie ")" : ""), escapes, at_tie
        if (n) printf ", online %.1f before and %.1f after, on average", before / n, after / n
        printf "; best online evaluation %.1f at step %d%s", best, best_step, (early ? " (in the random phase)" : "")
        online = nlate["online"] ? late["online"] / nlate["online"] : 0
        target = nlate["target"] ? late["target"] / nlate["target"] : 0
        printf "; second half: online %.1f", online
        if (nlate["target"]) printf ", target %.1f", target
        printf "\nTOTAL\t%d\t%d\t%d\t%d\t%d\t%d\t%.6f\t%.6f\t%d\t%d\t%.6f\t%.6f\t%d\n", tests, swaps, ties, (ties > 0),
               escapes, at_tie, before, after, n, (early ? 1 : 0), online, target, (nlate["target"] > 0)
      }' "$run/evaluations.csv" "$swaps"
  done)
  grep -v '^TOTAL' <<< "$out"
  grep '^TOTAL' <<< "$out" | awk -F'\t' -v dir="$arg" '
      { runs++; tests += $2; swaps += $3; ties += $4; tied += $5; escapes += $6; at_tie += $7; before += $8; after += $9
        n += $10; early += $11; online += $12; target += $13; targets += $14 }
      END {
        printf "%s: %d runs; %d tests, %d swaps; %d at a flat tie, in %d runs; %d escapes, %d at a flat tie", dir, runs,
               tests, swaps, ties, tied, escapes, at_tie
        if (n) printf "; online %.1f before an escape and %.1f after, on average", before / n, after / n
        printf "; %d runs saturated in the random phase; second half: online %.1f", early, online / runs
        if (targets == runs) printf ", target %.1f", target / runs
        printf " (the mean of the runs)\n" }'
done
