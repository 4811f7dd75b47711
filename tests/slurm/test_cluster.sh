#!/usr/bin/env bash
# tests/slurm/test_cluster.sh [WORKDIR] -- self-test of tests/slurm/cluster.sh.
#
# Brings up a private one-node Slurm cluster, runs a 4-task job array
# (throttled to 2 at a time) and a job that depends on it, then requeues
# running tasks with `scontrol requeue` and checks what they see: a SIGTERM
# first, SIGKILL KillWait seconds later for a task that ignores it, and a
# second run with SLURM_RESTART_COUNT=1.  Jobs only sleep and echo.
#
# Exit status: 0 passed, 77 skipped (not root, Slurm or munge missing, no
# free ports), 1 failed.  Without WORKDIR a temporary folder under
# ${TMPDIR:-/tmp} is used and removed after a pass; on failure it is kept
# and its path printed (daemon logs are in WORKDIR/cluster/log).
# shellcheck source-path=SCRIPTDIR disable=SC2317  # (cleanup runs from trap)
set -u
set -o pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=cluster.sh
source "$here/cluster.sh"

t_begin=$(date +%s.%N)
me=test_cluster.sh

if ! reason=$(slurm_cluster_can_run); then
    echo "SKIPPED: $reason"
    exit 77
fi

# Short waits keep the test well under a minute; a caller may override.
export SLURM_CLUSTER_KILLWAIT=${SLURM_CLUSTER_KILLWAIT:-5}
export SLURM_CLUSTER_CRED_EXPIRE=${SLURM_CLUSTER_CRED_EXPIRE:-5}

if [[ -n ${1:-} ]]; then
    work=$1; own_work=0
    mkdir -p "$work" || exit 1
else
    work=$(mktemp -d "${TMPDIR:-/tmp}/slurm-test.XXXXXX") || exit 1
    own_work=1
fi
jobs=$work/jobs
# A WORKDIR given twice must not see the last run's files.
rm -rf "$jobs"
mkdir -p "$jobs" || exit 1

failed=0

elapsed() { awk -v a="$t_begin" -v b="$(date +%s.%N)" 'BEGIN {printf "%.0f", b - a}'; }
fail() { echo "$me: FAIL: $*" >&2; failed=1; exit 1; }
note() { echo "$me: $*"; }

cleanup() {
    local rc=$? left
    trap - EXIT TERM INT
    slurm_cluster_stop
    # Nothing we started may survive: munged, slurmctld, slurmd, their
    # children, slurmstepd and the job processes under it.
    left=$(slurm_cluster_leftovers | tr '\n' ' ')
    if [[ -n $left ]]; then
        echo "$me: FAIL: processes left after stop: $left" >&2
        # shellcheck disable=SC2086
        ps -o pid,ppid,stat,args -p $left >&2 2>/dev/null
        rc=1
    else
        note "no process of this cluster left after stop"
    fi
    local others p
    others=$(for p in slurmctld slurmd slurmstepd munged; do pgrep -a -x "$p"; done 2>/dev/null |
        grep -v '<defunct>')
    [[ -n $others ]] && note "other Slurm/munge processes on this machine (not ours): $(echo "$others" | tr '\n' ';')"
    if ((rc == 0 && !failed)); then
        echo "$me: passed ($(elapsed) s)"
        ((own_work)) && rm -rf "$work"
    else
        ((rc == 0)) && rc=1
        echo "$me: failed after $(elapsed) s; logs kept in $work/cluster/log" >&2
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

# wait_gone ID SECONDS: until squeue no longer lists job (or array) ID.
wait_gone() {
    local id=$1 deadline=$((SECONDS + $2))
    while ((SECONDS < deadline)); do
        [[ -z $(squeue -h -j "$id" -o %i 2>/dev/null) ]] && return 0
        sleep 0.5
    done
    echo "$me: job $id still queued after $2 s:" >&2
    squeue >&2
    return 1
}
# wait_file PATH SECONDS
wait_file() {
    local deadline=$((SECONDS + $2))
    while ((SECONDS < deadline)); do
        [[ -s $1 ]] && return 0
        sleep 0.1
    done
    return 1
}
# job_field ID FIELD: FIELD=value from `scontrol show job -o ID` (first line).
job_field() {
    scontrol show job -o "$1" 2>/dev/null | head -n 1 | tr ' ' '\n' |
        sed -n "s/^$2=//p"
}
now() { date +%s.%N; }
minus() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a - b}'; }

# ------------------------------------------------------------------ start --
slurm_cluster_start "$work/cluster" || fail "cluster did not start"
note "cluster up in $SLURM_CLUSTER_STARTUP_S s (ports $SLURM_CLUSTER_CTLD_PORT/$SLURM_CLUSTER_SLURMD_PORT, $SLURM_CLUSTER_CPUS CPUs, partition $SLURM_CLUSTER_PARTITION)"

# ------------------------------------------------- array + dependent job --
# Jobs get OUTDIR from the environment sbatch runs in (the default
# --export=ALL).  --export=ALL,OUTDIR=... would make slurmd load root's
# login environment first (_get_user_env in slurmd.log), 2-4 s per job here.
cat >"$jobs/task.sh" <<'EOF'
#!/bin/bash
# One sweep task: note start and end, sleep a little, write the index.
i=$SLURM_ARRAY_TASK_ID
echo "$(date +%s.%N) start" >"$OUTDIR/times_$i.txt"
sleep 1
echo "$i" >"$OUTDIR/task_$i.txt"
echo "$(date +%s.%N) end" >>"$OUTDIR/times_$i.txt"
EOF
cat >"$jobs/collect.sh" <<'EOF'
#!/bin/bash
cat "$OUTDIR"/task_{0..3}.txt >"$OUTDIR/all.txt"
EOF

t0=$(now)
aid=$(OUTDIR=$jobs sbatch --parsable --job-name=t-array --array=0-3%2 --requeue \
    -o "$jobs/task_%A_%a.out" "$jobs/task.sh") ||
    fail "sbatch of the array failed"
aid=${aid%%;*}
cid=$(OUTDIR=$jobs sbatch --parsable --job-name=t-collect --dependency=afterok:"$aid" \
    --kill-on-invalid-dep=yes \
    -o "$jobs/collect_%j.out" "$jobs/collect.sh") ||
    fail "sbatch of the collect job failed"
cid=${cid%%;*}
note "array $aid (0-3%2) and collect job $cid (afterok:$aid) submitted"

wait_gone "$aid" 30 || fail "array $aid did not finish"
wait_gone "$cid" 15 || fail "collect job $cid did not finish"
t_array=$(minus "$(now)" "$t0")

[[ $(job_field "$cid" JobState) == COMPLETED ]] ||
    fail "collect job state $(job_field "$cid" JobState), expected COMPLETED"
[[ $(job_field "$cid" ExitCode) == 0:0 ]] || fail "collect job exit code $(job_field "$cid" ExitCode)"
expected=$(printf '%s\n' 0 1 2 3)
[[ -f $jobs/all.txt && $(cat "$jobs/all.txt") == "$expected" ]] ||
    fail "all.txt is '$(tr '\n' ' ' <"$jobs/all.txt" 2>/dev/null)', expected '0 1 2 3'"
# Every task ended COMPLETED with exit code 0 (jobcomp/filetxt has one
# line per finished job; no slurmdbd, so no sacct).
n_ok=$(grep -c "ArrayJobId=$aid .*JobState=COMPLETED\|JobState=COMPLETED.*ArrayJobId=$aid " \
    "$SLURM_CLUSTER_LOGDIR/jobcomp.txt")
[[ $n_ok == 4 ]] || fail "jobcomp.txt lists $n_ok completed tasks of $aid, expected 4"
# At most 2 tasks at once (%2; the node has $SLURM_CLUSTER_CPUS CPUs).
max_at_once=$(for i in 0 1 2 3; do
    awk -v i="$i" 'NR == 1 {s = $1} NR == 2 {print s, 1; print $1, -1}' "$jobs/times_$i.txt"
done | sort -k1,1g -k2,2n | awk '{c += $2; if (c > m) m = c} END {print m}')
((max_at_once <= 2)) || fail "$max_at_once tasks ran at once, the throttle is 2"
note "array + collect done in $t_array s after submit; at most $max_at_once tasks ran at once; all.txt = 0 1 2 3"

# ------------------------------------------------------------- requeue --
# trap.sh: traps TERM, writes "got TERM" and exits 5 when signalled; on its
# rerun (SLURM_RESTART_COUNT set) it finishes at once.
cat >"$jobs/trap.sh" <<'EOF'
#!/bin/bash
log=$OUTDIR/trap_${SLURM_ARRAY_TASK_ID}.log

if [[ -n ${SLURM_RESTART_COUNT:-} ]]; then
    echo "rerun restart=$SLURM_RESTART_COUNT $(date +%s.%N)" >>"$log"
    echo "rerun output"
    exit 0
fi
trap 'echo "got TERM $(date +%s.%N)" >>"$log"; exit 5' TERM
echo "first run output" # to the -o file: is it kept after the rerun?
echo "ready restart=${SLURM_RESTART_COUNT:-unset} $(date +%s.%N)" >>"$log"
sleep 60 &
wait $!
echo "not signalled" >>"$log"
EOF
# stubborn.sh: ignores TERM and keeps a heartbeat, so the time of SIGKILL
# shows; on its rerun it finishes at once.
cat >"$jobs/stubborn.sh" <<'EOF'
#!/bin/bash
log=$OUTDIR/stubborn.log
if [[ -n ${SLURM_RESTART_COUNT:-} ]]; then
    echo "rerun restart=$SLURM_RESTART_COUNT $(date +%s.%N)" >>"$log"
    exit 0
fi
trap 'echo "TERM ignored $(date +%s.%N)" >>"$log"' TERM
echo "ready $(date +%s.%N)" >>"$log"
while :; do date +%s.%N >"$OUTDIR/stubborn.beat"; sleep 0.1; done
EOF

rid=$(OUTDIR=$jobs sbatch --parsable --job-name=t-trap --array=0 --requeue \
    -o "$jobs/trap_%A_%a.out" "$jobs/trap.sh") ||
    fail "sbatch of trap.sh failed"
rid=${rid%%;*}
sid=$(OUTDIR=$jobs sbatch --parsable --job-name=t-stubborn --requeue \
    -o "$jobs/stubborn_%j.out" "$jobs/stubborn.sh") ||
    fail "sbatch of stubborn.sh failed"
sid=${sid%%;*}
wait_file "$jobs/trap_0.log" 15 || fail "task ${rid}_0 did not start"
wait_file "$jobs/stubborn.log" 15 || fail "job $sid did not start"
sleep 0.3
t_req=$(now)
scontrol requeue "${rid}_0" "$sid" || fail "scontrol requeue ${rid}_0 $sid failed"
note "requeued running task ${rid}_0 and job $sid"
sleep 1
pend_reason=$(job_field "${rid}_0" Reason)
pend_begin=$(job_field "${rid}_0" StartTime)

wait_gone "$rid" 30 || fail "task ${rid}_0 did not run again"
wait_gone "$sid" 30 || fail "job $sid did not run again"

log=$jobs/trap_0.log
grep -q '^got TERM' "$log" || fail "trap.sh never saw SIGTERM: $(cat "$log")"
grep -q '^rerun restart=1 ' "$log" || fail "no rerun with SLURM_RESTART_COUNT=1: $(cat "$log")"
grep -q '^not signalled' "$log" && fail "trap.sh's sleep ended on its own"
[[ $(job_field "${rid}_0" JobState) == COMPLETED ]] ||
    fail "task ${rid}_0 state $(job_field "${rid}_0" JobState) after rerun"
[[ $(job_field "${rid}_0" Restarts) == 1 ]] ||
    fail "task ${rid}_0 Restarts=$(job_field "${rid}_0" Restarts), expected 1"
t_term=$(awk '/^got TERM/ {print $3}' "$log")
t_rerun=$(awk '/^rerun/ {print $3}' "$log")
term_latency=$(minus "$t_term" "$t_req")
rerun_after=$(minus "$t_rerun" "$t_req")
if grep -q '^first run output' "$jobs/trap_${rid}_0.out"; then out_mode=appended; else out_mode=truncated; fi

slog=$jobs/stubborn.log
grep -q '^TERM ignored' "$slog" || fail "stubborn.sh never saw SIGTERM"
grep -q '^rerun restart=1 ' "$slog" || fail "stubborn.sh did not run again"
s_term=$(awk '/^TERM ignored/ {print $3; exit}' "$slog")
s_last=$(cat "$jobs/stubborn.beat")
kill_after=$(minus "$s_last" "$s_term")
kw=$SLURM_CLUSTER_KILLWAIT
awk -v k="$kill_after" -v w="$kw" 'BEGIN {exit !(k > w - 1.5 && k < w + 3)}' ||
    fail "SIGKILL came $kill_after s after SIGTERM, KillWait is $kw"

note "requeue: SIGTERM reached the task ${term_latency} s after scontrol requeue;" \
    "while pending: Reason=$pend_reason StartTime=$pend_begin;" \
    "rerun (SLURM_RESTART_COUNT=1) started ${rerun_after} s after the requeue;" \
    "its -o file was $out_mode"
note "requeue: a task ignoring SIGTERM got SIGKILL about ${kill_after} s after SIGTERM (KillWait=$kw)"

exit 0
