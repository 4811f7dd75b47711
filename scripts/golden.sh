#!/usr/bin/env bash
# Makes the golden test's committed data (tests/golden/): runs every case of tests/golden/cases.txt
# with the portable build and keeps its config.json (the conditions) and its CSV files under
# tests/data/golden/NAME/. Run it only when a change means to move learning results, and say so in
# the commit. The bytes hold for the conditions in config.json (README.md, "Same bits on another
# machine"); the test skips elsewhere.
#   bash scripts/golden.sh            (builds the portable preset first; about a minute of runs)
#   RL_BIN=/path/to/bin bash scripts/golden.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${RL_BIN:-}" ]; then
  cmake --preset portable > /dev/null
  cmake --build --preset portable --target ch04_dqn ch06_ddpg ch07_td3 ch09_conservative_td3
  RL_BIN=build/portable/bin
fi
data=tests/data/golden
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -v '^#' tests/golden/cases.txt | while read -r name exe args; do
  [ -n "$name" ] || continue
  # shellcheck disable=SC2086
  "$RL_BIN/$exe" $args --out "$tmp/$name" --quiet > /dev/null
  rm -rf "${data:?}/$name"
  mkdir -p "$data/$name"
  cp "$tmp/$name/config.json" "$tmp/$name"/*.csv "$data/$name/"
  echo "golden: $name: $(cd "$data/$name" && ls ./*.csv | xargs -n1 basename | tr '\n' ' ')"
done
