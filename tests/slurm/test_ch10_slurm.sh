#!/usr/bin/env bash
# tests/slurm/test_ch10_slurm.sh CH10 WORKDIR [LOCAL_RESULTS] -- ch10_experiments on a real (private,
# one-node) Slurm.
#
# Runs `figure3 --scale smoke` twice: with --backend local, and with --backend slurm on a cluster
# brought up by cluster.sh (one job array, one collect job after it). While the array runs, one
# task that is in mid-run is requeued with `scontrol requeue`: Slurm sends it SIGTERM, the run
# writes a checkpoint and exits 5, the task runs again and resumes. The test passes when the
# collect job has written results.json and it equals the local one byte for byte, and the
# requeued run's log shows the stop and the resume.
#
# Exit status: 0 passed, 77 skipped (not root, no Slurm, ports taken), 1 failed.
set -u
set -o pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=cluster.sh
source "$here/cluster.sh"
ch10=${1:?usage: test_ch10_slurm.sh CH10_EXPERIMENTS WORKDIR}
work=${2:?usage: test_ch10_slurm.sh CH10_EXPERIMENTS WORKDIR}
me=test_ch10_slurm.sh
t0=$(date +%s)
fail() { echo "$me: FAILED: $*" >&2; exit 1; }

if ! reason=$(slurm_cluster_can_run); then
  echo "SKIPPED: $reason"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" || fail "cannot create $work"
export SLURM_CLUSTER_KILLWAIT=${SLURM_CLUSTER_KILLWAIT:-10} SLURM_CLUSTER_CRED_EXPIRE=${SLURM_CLUSTER_CRED_EXPIRE:-5}
trap slurm_cluster_stop EXIT
trap 'exit 143' TERM INT

# The reference: the same plan, run here (or LOCAL_RESULTS, the results.json of such a run).
local_results=${3:-}
if [ -z "$local_results" ]; then
  "$ch10" run figure3 --scale smoke --out "$work/local" > "$work/local.log" 2>&1 ||
    fail "the local run failed: $(tail -3 "$work/local.log")"
  local_results=$work/local/figure3/smoke/results/results.json
fi
[ -f "$local_results" ] || fail "no local results.json at $local_results"

slurm_cluster_start "$work/cluster" > "$work/cluster.log" 2>&1 || fail "the cluster did not start: $(tail -5 "$work/cluster.log")"
"$ch10" run figure3 --scale smoke --backend slurm --out "$work/slurm" > "$work/submit.log" 2>&1 ||
  fail "submitting failed: $(cat "$work/submit.log")"
cat "$work/submit.log"
jobs_file=$work/slurm/figure3/smoke/slurm/jobs.txt
array=$(awk '$1 == "array" { print $2 }' "$jobs_file")
collect=$(awk '$1 == "collect" { print $2 }' "$jobs_file")
[ -n "$array" ] && [ -n "$collect" ] || fail "no job ids in $jobs_file"

# Requeue the first Ant task (the longest runs) once it has written its first checkpoint: its
# folder then holds checkpoints/ and the requeue lands in mid-run.
plan=$work/slurm/figure3/smoke/plan.tsv
requeued=""
for _ in $(seq 1 600); do
  while IFS=$'\t' read -r dir _; do
    case $dir in */Ant/*) ;; *) continue ;; esac
    if compgen -G "$dir/checkpoints/step_*" > /dev/null && [ ! -f "$dir/summary.json" ]; then
      index=$(($(grep -n -F "$dir	" "$plan" | cut -d: -f1) - 1))
      if scontrol requeue "${array}_${index}" 2> /dev/null; then requeued=$dir; break; fi
    fi
  done < "$plan"
  [ -n "$requeued" ] && break
  sleep 0.1
done
[ -n "$requeued" ] || fail "no Ant task was caught in mid-run to requeue"
echo "$me: requeued ${array}_${index} ($requeued)"

# Wait for the collect job (with the requeued task's restart, a minute at most here).
for _ in $(seq 1 1800); do
  state=$(scontrol show job "$collect" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1)
  case $state in
    COMPLETED) break ;;
    FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) fail "the collect job ended $state" ;;
  esac
  sleep 0.2
done
[ "${state:-}" = COMPLETED ] || fail "the collect job did not complete in time (state: ${state:-unknown})"
slurm_results=$work/slurm/figure3/smoke/results/results.json
cmp -s "$local_results" "$slurm_results" || fail "results.json differs between --backend local and --backend slurm"
log=$work/slurm/figure3/smoke/logs/$(echo "${requeued#"$work/slurm/figure3/smoke/"}" | tr / _).log
grep -q "stopped: SIGTERM at step" "$log" || fail "the requeued run's log shows no stop by SIGTERM: $log"
grep -q -- "--resume" "$log" || fail "the requeued run was not resumed: $log"
echo "$me: passed ($(($(date +%s) - t0)) s): results.json equal for local and slurm; a requeued task stopped and resumed"
