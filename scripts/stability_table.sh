#!/usr/bin/env bash
# The paper's Table 1 statistic for every algorithm under DIR (DIR/<algo>/<task>/seed<k>/):
# for each seed, the standard deviation (ddof 1) of the returns of its last 100 training episodes
# (episodes.csv) and of the mean returns of its last 20 evaluations of the online and of the target
# actor (evaluations.csv); the table shows the maximum over seeds, and the swaps per seed.
# No seed is left out. Prints a Markdown table; --per-seed prints each seed's values instead.
#   bash scripts/stability_table.sh [--per-seed] figures/data/ch09
set -euo pipefail
per_seed=false
if [ "${1:-}" = --per-seed ]; then per_seed=true; shift; fi
dir=${1:?usage: stability_table.sh [--per-seed] DIR}
[ -d "$dir" ] || { echo "stability_table.sh: $dir: no such folder" >&2; exit 2; }
sd_last() {  # sd_last N: sample std of the last N numbers on stdin
  tail -n "$1" | awk '{ x[NR] = $1; s += $1 } END { if (NR < 2) { print "nan"; exit } m = s / NR; for (i = 1; i <= NR; i++) v += (x[i] - m)^2; printf "%.2f", sqrt(v / (NR - 1)) }'
}
col() {  # col FILE NAME...: the columns NAME... of a CSV file, by header name, comma separated
  awk -F, -v names="$2" 'NR == 1 { n = split(names, want, " "); for (i = 1; i <= NF; i++) idx[$i] = i; next }
    { line = ""; for (k = 1; k <= n; k++) line = line (k > 1 ? "," : "") $(idx[want[k]]); print line }' "$1"
}
if $per_seed; then
  echo "| algorithm | task | seed | std, last 100 training episodes | std, last 20 evaluations (online) | std, last 20 evaluations (target) | swaps |"
else
  echo "| algorithm | task | seeds | max std, last 100 training episodes | max std, last 20 evaluations (online) | max std, last 20 evaluations (target) | swaps per seed |"
fi
echo "|---|---|---|---|---|---|---|"
for algo_dir in "$dir"/*/; do
  for task_dir in "$algo_dir"*/; do
    [ -d "$task_dir" ] || continue
    algo=$(basename "$algo_dir"); task=$(basename "$task_dir")
    max_train=0; max_on=0; max_tg=0; swaps=""; n=0
    for seed in "$task_dir"seed*; do
      [ -f "$seed/episodes.csv" ] || continue
      n=$((n + 1))
      tr=$(col "$seed/episodes.csv" "return" | sd_last 100)
      on=$(col "$seed/evaluations.csv" "step actor return" | awk -F, '$2 == "online" { s[$1] += $3; c[$1]++ } END { for (k in s) print k, s[k] / c[k] }' | sort -n | awk '{ print $2 }' | sd_last 20)
      tg=$(col "$seed/evaluations.csv" "step actor return" | awk -F, '$2 == "target" { s[$1] += $3; c[$1]++ } END { for (k in s) print k, s[k] / c[k] }' | sort -n | awk '{ print $2 }' | sd_last 20)
      max_train=$(awk -v a="$max_train" -v b="$tr" 'BEGIN { print (b > a ? b : a) }')
      max_on=$(awk -v a="$max_on" -v b="$on" 'BEGIN { print (b > a ? b : a) }')
      max_tg=$(awk -v a="$max_tg" -v b="$tg" 'BEGIN { print (b > a ? b : a) }')
      if [ -f "$seed/swaps.csv" ]; then
        sw=$(col "$seed/swaps.csv" "swap" | awk '{ s += $1 } END { print s + 0 }')
      else
        sw=-
      fi
      swaps="$swaps$sw "
      if $per_seed; then echo "| $algo | $task | $(basename "$seed") | $tr | $on | $tg | $sw |"; fi
    done
    if ! $per_seed; then echo "| $algo | $task | $n | $max_train | $max_on | $max_tg | ${swaps% } |"; fi
  done
done
