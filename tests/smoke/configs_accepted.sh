#!/bin/bash
# Every committed run's config.toml under figures/data/ is still accepted by the executable that
# wrote it (`PROGRAM --config FILE --dry-run`, into a folder that does not exist): a newer build must read the settings of the runs
# the figures come from, and --dry-run writes nothing. The program is named in the sibling config.json.
#   tests/smoke/configs_accepted.sh BIN_DIR DATA_DIR
set -uo pipefail
bin=$1 data=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
n=0 bad=0
while IFS= read -r toml; do
  json=${toml%.toml}.json
  program=$(grep -o '"program": *"[^"]*"' "$json" | head -1 | sed 's/.*: *"\(.*\)"/\1/')
  if [ -z "$program" ] || [ ! -x "$bin/$program" ]; then
    echo "FAIL: $toml: no program in $json, or $bin/$program is not built"; bad=$((bad + 1)); continue
  fi
  if ! out=$("$bin/$program" --config "$toml" --dry-run --out "$scratch/none" 2>&1 > /dev/null); then
    echo "FAIL: $program --config $toml --dry-run: $out"; bad=$((bad + 1))
  elif [ -e "$scratch/none" ]; then
    echo "FAIL: $program --config $toml --dry-run wrote $scratch/none"; bad=$((bad + 1)); rm -rf "$scratch/none"
  fi
  n=$((n + 1))
done < <(find "$data" -name config.toml | sort)
echo "$n committed config.toml files checked, $bad refused"
[ "$n" -gt 0 ] && [ "$bad" = 0 ]
