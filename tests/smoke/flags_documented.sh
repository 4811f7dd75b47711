#!/bin/bash
# Every flag a chapter executable's --help lists is documented in docs/interfaces.md, in a table of
# a section that applies to that executable, and every flag documented there is one it has: the
# reference cannot drift from the programs (their --help is the one doc of each setting; the tables
# add the allowed values and the why).
#   bash tests/smoke/flags_documented.sh BIN_DIR ROOT
set -euo pipefail
bin=$1 root=$2
doc=$root/docs/interfaces.md
# The flags of the tables under the headings that match $2 (an extended regex of "### " lines).
documented() {
  awk -v want="$1" '
    /^#/ { on = ($0 ~ want) }
    on && /^\| `--/ { split($0, cells, "|"); print cells[2] }' "$doc" |
    grep -o -- '--[a-z0-9][a-z0-9-]*' | grep -v -- '^--no-$' | sort -u
}
# The flags --help lists (the --no-x of a boolean is its --x; -h/--help is CLI11's own).
helped() {
  "$bin/$1" --help | grep -o -- '^ *-[a-z], --[a-z0-9-]*\|^ *--[a-z0-9-]*' | grep -o -- '--[a-z0-9-]*' |
    grep -v -- '^--help$' | sed 's/^--no-/--/' | sort -u
}
common='^## Flags every chapter has'
status=0
check() {  # program, the heading regex of its sections, and "presets" if it has --preset
  local program=$1 sections="$common|$2"
  local doc_flags help_flags
  doc_flags=$(documented "$sections" | sed 's/^--no-/--/')
  # --preset is documented in the prose of its own section, "## Presets".
  if [ "${3:-}" = presets ] && awk '/^## Presets/ { on = 1; next } /^## / { on = 0 } on' "$doc" | grep -q -- '`--preset NAME`'; then
    doc_flags=$(printf '%s\n--preset' "$doc_flags")
  fi
  doc_flags=$(echo "$doc_flags" | sort -u)
  help_flags=$(helped "$program")
  local missing extra
  missing=$(comm -13 <(echo "$doc_flags") <(echo "$help_flags"))
  extra=$(comm -23 <(echo "$doc_flags") <(echo "$help_flags"))
  if [ -n "$missing" ]; then echo "$program: --help has flags docs/interfaces.md does not document: $(echo $missing)"; status=1; fi
  if [ -n "$extra" ]; then echo "$program: docs/interfaces.md documents flags it does not have: $(echo $extra)"; status=1; fi
  if [ -z "$missing$extra" ]; then echo "$program: $(echo "$help_flags" | wc -l) flags, each documented"; fi
}
check ch01_value_iteration '^### Tabular task flags|^### `ch01_value_iteration`'
check ch02_policy_iteration '^### Tabular task flags|^### `ch02_policy_iteration`'
check ch03_neural_networks '^### `ch03_neural_networks`'
check ch04_dqn '^### `ch04_dqn`'
check ch05_mujoco_tasks '^### `ch05_mujoco_tasks`'
check ch06_ddpg '^### Loop flags|^### DDPG flags|^### `ch06_ddpg` and `ch07_td3`' presets
check ch07_td3 '^### Loop flags|^### DDPG flags|^### TD3 flags|^### `ch06_ddpg` and `ch07_td3`' presets
check ch08_random_walk '^### `ch08_random_walk`'
check ch09_conservative_td3 '^### Loop flags|^### DDPG flags|^### TD3 flags|^### `ch09_conservative_td3`' presets
exit $status
