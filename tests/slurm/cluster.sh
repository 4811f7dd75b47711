# tests/slurm/cluster.sh -- a private one-node Slurm cluster for tests.
# shellcheck shell=bash
#
# Source this file from bash, then:
#
#   source tests/slurm/cluster.sh
#   if ! reason=$(slurm_cluster_can_run); then
#       echo "SKIPPED: $reason"; exit 77
#   fi
#   trap slurm_cluster_stop EXIT
#   slurm_cluster_start "$dir" || exit 1
#   sbatch ...            # SLURM_CONF now points at "$dir/etc/slurm.conf"
#
# Everything the cluster writes lives under DIR: its configuration (etc/),
# its own munge key and socket (munge/), the controller's queue (state/),
# slurmd's spool (spool/) and all daemon logs and pid files (log/).  Nothing
# under /etc/slurm or /etc/munge is read or written, and no init script or
# systemd unit is involved.  tests/slurm/README.md gives the reason for each
# slurm.conf line and the behaviour measured with it.
#
# After slurm_cluster_start these variables are set (and exported):
#   SLURM_CONF                 DIR/etc/slurm.conf (every Slurm client reads it)
#   SLURM_CLUSTER_DIR          DIR (absolute)
#   SLURM_CLUSTER_LOGDIR       DIR/log: slurmctld.log, slurmd.log, munged.log,
#                              jobcomp.txt (one line per finished job: state,
#                              exit code; there is no slurmdbd, so no sacct)
#   SLURM_CLUSTER_NAME         the ClusterName (td3ci)
#   SLURM_CLUSTER_PARTITION    the only partition, the default one (ci)
#   SLURM_CLUSTER_NODE         the node name (hostname -s)
#   SLURM_CLUSTER_CPUS         CPUs of the node (nproc)
#   SLURM_CLUSTER_CTLD_PORT, SLURM_CLUSTER_SLURMD_PORT   the ports in use
#   SLURM_CLUSTER_MUNGE_SOCKET the munged socket the cluster uses
#   SLURM_CLUSTER_STARTUP_S    seconds from the call to an idle node
# and, not exported: SLURM_CLUSTER_PIDS (munged, slurmctld, slurmd).
#
# Settings the caller may export before slurm_cluster_start:
#   SLURM_CLUSTER_KILLWAIT     KillWait: seconds from SIGTERM to SIGKILL when a
#                              job is requeued, cancelled or hits its time
#                              limit (Slurm's default, 30)
#   SLURM_CLUSTER_CRED_EXPIRE  credential lifetime; a requeued job is held for
#                              this long plus 1 s before it may start again
#                              (10; Slurm's default is 120)
#   SLURM_CLUSTER_PORTS        port range to choose from, "LOW-HIGH"
#                              (16800-17799)
#   SLURM_CLUSTER_TIMEOUT      seconds to wait for the node to be idle (30)
#   SLURM_CLUSTER_QUIET        1: no progress messages on stderr

# ---------------------------------------------------------------- helpers --

_slurm_cluster_say() {
    [[ ${SLURM_CLUSTER_QUIET:-0} == 1 ]] || echo "slurm_cluster: $*" >&2
}

# True when nothing listens on TCP port $1 (checked with ss, or by trying
# to connect when ss is missing).
_slurm_cluster_port_free() {
    local port=$1
    if command -v ss >/dev/null 2>&1; then
        [[ -z $(ss -Htln "sport = :$port" 2>/dev/null) ]]
    else
        ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null
    fi
}

# Prints two free ports "P P+1" from SLURM_CLUSTER_PORTS, starting at a random
# place in the range so that two instances seldom try the same pair; skips
# the P listed in $1 (pairs already tried).
_slurm_cluster_pick_ports() {
    local tried=" ${1:-} " range=${SLURM_CLUSTER_PORTS:-16800-17799}
    local low=${range%-*} high=${range#*-}
    local span=$((high - low)) i p
    ((span >= 1)) || return 1
    local start=$((RANDOM % span))
    for ((i = 0; i < span; i++)); do
        p=$((low + (start + i) % span))
        [[ $tried == *" $p "* ]] && continue
        if _slurm_cluster_port_free "$p" && _slurm_cluster_port_free $((p + 1)); then
            echo "$p $((p + 1))"
            return 0
        fi
    done
    return 1
}

# Memory for the node line: MemTotal in MiB less 5% (at least 64 MiB less).
# Declaring more than slurmd finds would drain the node.
_slurm_cluster_real_memory() {
    local kib mib margin
    kib=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo)
    mib=$((kib / 1024))
    margin=$((mib / 20))
    ((margin < 64)) && margin=64
    echo $((mib - margin))
}

# A munged answers on socket $1.
_slurm_cluster_munge_ok() {
    munge --socket="$1" -n 2>/dev/null | unmunge --socket="$1" >/dev/null 2>&1
}

# True when pid $1 exists and is not a zombie (a reparented slurmstepd stays
# a zombie for a moment until pid 1 reaps it).
_slurm_cluster_alive() {
    local st
    kill -0 "$1" 2>/dev/null || return 1
    read -r st 2>/dev/null <"/proc/$1/stat" || return 1
    st=${st##*) }
    [[ ${st:0:1} != Z ]]
}

# Pids of the step daemons and batch scripts of the cluster in DIR=$1:
# slurmstepd processes that hold DIR/log/slurmd.log open (they log there)
# and slurm_script processes run from DIR/spool.  slurmstepd detaches from
# slurmd (its parent is pid 1), so slurmd's pid does not lead to them.
_slurm_cluster_job_pids() {
    local dir=$1 d comm cmd fd
    for d in /proc/[0-9]*; do
        read -r comm 2>/dev/null <"$d/comm" || continue
        case $comm in
            slurmstepd)
                for fd in "$d"/fd/*; do
                    if [[ $(readlink "$fd" 2>/dev/null) == "$dir/log/slurmd.log" ]]; then
                        echo "${d#/proc/}"; break
                    fi
                done ;;
            slurm_script)
                cmd=$(tr '\0' ' ' 2>/dev/null <"$d/cmdline")
                [[ $cmd == *"$dir/spool/"* ]] && echo "${d#/proc/}" ;;
        esac
    done
}

# The pids given and all their descendants (walking /proc/*/stat parents).
_slurm_cluster_tree() {
    local -A kids=()
    local stat pid ppid rest
    for stat in /proc/[0-9]*/stat; do
        read -r rest 2>/dev/null <"$stat" || continue
        pid=${rest%% *}
        rest=${rest##*) }          # after the "(comm) " field
        read -r _ ppid _ <<<"$rest"
        kids[$ppid]+="$pid "
    done
    local queue=("$@") out=()
    while ((${#queue[@]})); do
        pid=${queue[0]}; queue=("${queue[@]:1}")
        out+=("$pid")
        # shellcheck disable=SC2206
        queue+=(${kids[$pid]:-})
    done
    echo "${out[@]}"
}

_slurm_cluster_tail_logs() {
    local f
    for f in "$SLURM_CLUSTER_DIR"/log/{munged.log,slurmctld.log,slurmd.log,slurmctld.out,slurmd.out}; do
        [[ -s $f ]] || continue
        echo "---- last lines of $f" >&2
        tail -n 12 "$f" >&2
    done
}

# TERM, then KILL after $2 seconds, to the pids in $1 (space separated);
# reaps those that are children of this shell.
_slurm_cluster_term_kill() {
    local pids grace=${2:-5} p alive
    read -ra pids <<<"$1"
    ((${#pids[@]})) || return 0
    kill -TERM "${pids[@]}" 2>/dev/null
    local deadline=$(( ${EPOCHREALTIME/./} + grace * 1000000 ))
    while (( ${EPOCHREALTIME/./} < deadline )); do
        alive=0
        for p in "${pids[@]}"; do _slurm_cluster_alive "$p" && { alive=1; break; }; done
        ((alive)) || break
        sleep 0.1
    done
    for p in "${pids[@]}"; do _slurm_cluster_alive "$p" && kill -KILL "$p" 2>/dev/null; done
    for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
    return 0
}

# ----------------------------------------------------------- public API --

# Prints a one-line reason and returns 1 when the harness cannot run here.
slurm_cluster_can_run() {
    local b
    if [[ $(id -u) != 0 ]]; then
        echo "needs root (slurmd runs jobs as their submitter)"; return 1
    fi
    for b in slurmctld slurmd sbatch squeue scontrol sinfo scancel munge unmunge; do
        if ! command -v "$b" >/dev/null 2>&1; then
            echo "$b not found (install slurm-wlm and munge)"; return 1
        fi
    done
    if ! command -v munged >/dev/null 2>&1 &&
        ! _slurm_cluster_munge_ok /run/munge/munge.socket.2; then
        echo "munged not found and no munged answers on the default socket"; return 1
    fi
    if ! _slurm_cluster_pick_ports >/dev/null; then
        echo "no two free adjacent ports in ${SLURM_CLUSTER_PORTS:-16800-17799}"; return 1
    fi
    return 0
}

# slurm_cluster_start DIR: writes DIR/etc/slurm.conf, starts munged (its own,
# under DIR/munge), slurmctld and slurmd, waits for the node to be idle and
# exports SLURM_CONF.  DIR's state/, spool/, log/ and munge/ are emptied
# first.  Returns non-zero (after printing the logs' last lines) on failure;
# call slurm_cluster_stop in any case.
slurm_cluster_start() {
    local dir=${1:?usage: slurm_cluster_start DIR}
    mkdir -p "$dir" || return 1
    dir=$(cd "$dir" && pwd -P) || return 1
    local t0ns
    t0ns=$(date +%s%N)

    SLURM_CLUSTER_DIR=$dir
    SLURM_CLUSTER_LOGDIR=$dir/log
    SLURM_CLUSTER_NAME=td3ci
    SLURM_CLUSTER_PARTITION=ci
    SLURM_CLUSTER_NODE=$(hostname -s)
    SLURM_CLUSTER_CPUS=$(nproc)
    SLURM_CLUSTER_PIDS=()
    SLURM_CLUSTER_CTLD_PID=
    SLURM_CLUSTER_SLURMD_PID=
    SLURM_CLUSTER_STOPPED=0
    export SLURM_CLUSTER_DIR SLURM_CLUSTER_LOGDIR SLURM_CLUSTER_NAME \
        SLURM_CLUSTER_PARTITION SLURM_CLUSTER_NODE SLURM_CLUSTER_CPUS

    # A fresh queue every time: old jobs in state/ would come back.
    rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
    mkdir -p "$dir"/{etc,spool,state,log,munge} || return 1
    chmod 0755 "$dir"/{etc,spool,state,log}
    chmod 0700 "$dir/munge"

    # ---- munge: our own key and socket, or the machine's running munged.
    local sock=$dir/munge/munge.socket i
    if command -v munged >/dev/null 2>&1; then
        if command -v mungekey >/dev/null 2>&1; then
            mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1
        fi
        [[ -s $dir/munge/munge.key ]] ||
            dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
        chmod 0600 "$dir/munge/munge.key"
        # --force: munged will not run as root without it.
        munged --foreground --force \
            --socket="$sock" --key-file="$dir/munge/munge.key" \
            --pid-file="$dir/munge/munged.pid" \
            --log-file="$dir/log/munged.log" \
            --seed-file="$dir/munge/munged.seed" \
            >>"$dir/log/munged.out" 2>&1 </dev/null &
        SLURM_CLUSTER_PIDS+=($!)
        for ((i = 0; i < 100; i++)); do
            _slurm_cluster_munge_ok "$sock" && break
            sleep 0.1
        done
        if ! _slurm_cluster_munge_ok "$sock"; then
            echo "slurm_cluster: munged did not answer on $sock" >&2
            _slurm_cluster_tail_logs; return 1
        fi
    else
        sock=/run/munge/munge.socket.2
        _slurm_cluster_say "reusing the running munged on $sock"
    fi
    SLURM_CLUSTER_MUNGE_SOCKET=$sock
    export SLURM_CLUSTER_MUNGE_SOCKET
    export SLURM_CONF=$dir/etc/slurm.conf

    # ---- slurm.conf and the daemons; other ports if a pair was taken
    # between the check and the bind (another instance starting).
    local attempt ports tried='' rc
    for attempt in 1 2 3; do
        ports=$(_slurm_cluster_pick_ports "$tried") || {
            echo "slurm_cluster: no free ports in ${SLURM_CLUSTER_PORTS:-16800-17799}" >&2
            return 1; }
        read -r SLURM_CLUSTER_CTLD_PORT SLURM_CLUSTER_SLURMD_PORT <<<"$ports"
        export SLURM_CLUSTER_CTLD_PORT SLURM_CLUSTER_SLURMD_PORT
        tried+=" $SLURM_CLUSTER_CTLD_PORT"
        _slurm_cluster_write_conf || return 1
        _slurm_cluster_launch
        rc=$?
        ((rc == 0)) && break
        _slurm_cluster_stop_daemons 2   # no jobs yet: a short grace
        if ((rc == 3)); then   # port taken: clean up and try another pair
            _slurm_cluster_say "ports $ports taken (attempt $attempt), trying others"
            mkdir -p "$dir/log/failed-$attempt"
            mv "$dir"/log/slurm{ctld,d}.{log,out} "$dir/log/failed-$attempt/" 2>/dev/null
            rm -rf "${dir:?}/state"/* "${dir:?}/spool"/*
            continue
        fi
        break
    done
    if ((rc != 0)); then
        echo "slurm_cluster: the cluster did not come up (logs in $dir/log)" >&2
        _slurm_cluster_tail_logs
        return 1
    fi
    SLURM_CLUSTER_STARTUP_S=$(awk -v a="$t0ns" -v b="$(date +%s%N)" \
        'BEGIN {printf "%.1f", (b - a) / 1e9}')
    export SLURM_CLUSTER_STARTUP_S
    _slurm_cluster_say "up in ${SLURM_CLUSTER_STARTUP_S} s: node $SLURM_CLUSTER_NODE," \
        "$SLURM_CLUSTER_CPUS CPUs, partition $SLURM_CLUSTER_PARTITION," \
        "ports $SLURM_CLUSTER_CTLD_PORT/$SLURM_CLUSTER_SLURMD_PORT, SLURM_CONF=$SLURM_CONF"
    return 0
}

_slurm_cluster_write_conf() {
    local dir=$SLURM_CLUSTER_DIR host=$SLURM_CLUSTER_NODE
    cat >"$SLURM_CONF" <<EOF
# Written by tests/slurm/cluster.sh for a private one-node test cluster;
# tests/slurm/README.md says why each line is here.
ClusterName=$SLURM_CLUSTER_NAME
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$SLURM_CLUSTER_CTLD_PORT
SlurmdPort=$SLURM_CLUSTER_SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_CLUSTER_MUNGE_SOCKET,cred_expire=${SLURM_CLUSTER_CRED_EXPIRE:-10}
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/log/slurmctld.pid
SlurmdPidFile=$dir/log/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerParameters=sched_interval=2
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
JobRequeue=1
KillWait=${SLURM_CLUSTER_KILLWAIT:-30}
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$SLURM_CLUSTER_CPUS RealMemory=$(_slurm_cluster_real_memory) State=UNKNOWN
PartitionName=$SLURM_CLUSTER_PARTITION Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

# Starts slurmctld and slurmd in foreground mode (-D) as background jobs of
# this shell.  Returns 0 once sinfo shows the node idle, 3 when a daemon
# died because its port was taken, 1 or 2 on other failures.
_slurm_cluster_launch() {
    local dir=$SLURM_CLUSTER_DIR
    # -c: start from an empty queue (no jobs recovered from state/).
    slurmctld -D -c -f "$SLURM_CONF" >>"$dir/log/slurmctld.out" 2>&1 </dev/null &
    SLURM_CLUSTER_CTLD_PID=$!
    slurmd -D -f "$SLURM_CONF" -N "$SLURM_CLUSTER_NODE" \
        >>"$dir/log/slurmd.out" 2>&1 </dev/null &
    SLURM_CLUSTER_SLURMD_PID=$!

    local deadline=$((SECONDS + ${SLURM_CLUSTER_TIMEOUT:-30})) state=
    while ((SECONDS < deadline)); do
        if ! _slurm_cluster_alive "$SLURM_CLUSTER_CTLD_PID" ||
            ! _slurm_cluster_alive "$SLURM_CLUSTER_SLURMD_PID"; then
            if grep -qi "address already in use" "$dir"/log/slurm{ctld,d}.{log,out} 2>/dev/null; then
                return 3
            fi
            echo "slurm_cluster: a daemon exited during start-up" >&2
            return 1
        fi
        # timeout: a stranger on our port may accept and never answer.
        state=$(timeout 3 sinfo -h -N -n "$SLURM_CLUSTER_NODE" -o '%T' 2>/dev/null)
        case $state in
            idle) return 0 ;;
            *drain*)
                echo "slurm_cluster: node is $state: $(sinfo -h -R -o '%E' 2>/dev/null)" >&2
                return 2 ;;
        esac
        # "down" and "unknown" pass once slurmd registers (ReturnToService=2).
        sleep 0.2
    done
    echo "slurm_cluster: node not idle after ${SLURM_CLUSTER_TIMEOUT:-30} s" \
        "(state: ${state:-no answer from slurmctld})" >&2
    return 1
}

# Stops slurmd and slurmctld of the current attempt (munged stays); $1 is
# the grace in seconds before SIGKILL (5).
_slurm_cluster_stop_daemons() {
    local tree
    # shellcheck disable=SC2086  # empty pids must vanish
    tree=$(_slurm_cluster_tree $SLURM_CLUSTER_SLURMD_PID $SLURM_CLUSTER_CTLD_PID)
    _slurm_cluster_term_kill "$SLURM_CLUSTER_SLURMD_PID $SLURM_CLUSTER_CTLD_PID" "${1:-5}"
    _slurm_cluster_term_kill "$tree" 1   # slurmscriptd, if it outlived them
    SLURM_CLUSTER_CTLD_PID='' SLURM_CLUSTER_SLURMD_PID=''
}

# Prints the pids (one a line) of this cluster's processes that are still
# alive: munged, slurmctld, slurmd, their children, slurmstepd and the job
# processes under them.  Empty after a clean slurm_cluster_stop.
slurm_cluster_leftovers() {
    [[ -n ${SLURM_CLUSTER_DIR:-} ]] || return 0
    local p
    # shellcheck disable=SC2046,SC2086  # empty pids must vanish
    for p in $(_slurm_cluster_tree ${SLURM_CLUSTER_PIDS[@]+"${SLURM_CLUSTER_PIDS[@]}"} \
        $SLURM_CLUSTER_CTLD_PID $SLURM_CLUSTER_SLURMD_PID \
        $(_slurm_cluster_job_pids "$SLURM_CLUSTER_DIR")); do
        [[ $p == "$$" || $p == "$BASHPID" ]] && continue
        _slurm_cluster_alive "$p" && echo "$p"
    done | sort -un
}

# Stops everything slurm_cluster_start started: cancels the jobs still in the
# queue (SIGKILL, no grace), stops slurmd and slurmctld, kills any slurmstepd
# and job process left behind, then stops munged (each TERM, then KILL after
# a few seconds) and waits for them.  Safe to call twice, and after a start
# that failed half way.
slurm_cluster_stop() {
    [[ -n ${SLURM_CLUSTER_DIR:-} ]] || return 0
    [[ ${SLURM_CLUSTER_STOPPED:-0} == 1 ]] && return 0
    SLURM_CLUSTER_STOPPED=1
    local dir=$SLURM_CLUSTER_DIR i ids

    # Jobs first, while the daemons can still end them cleanly.
    if [[ -n ${SLURM_CLUSTER_CTLD_PID:-} ]] && _slurm_cluster_alive "$SLURM_CLUSTER_CTLD_PID"; then
        ids=$(squeue -h -o %i 2>/dev/null)
        if [[ -n $ids ]]; then
            # shellcheck disable=SC2086
            scancel --quiet --full --signal=KILL $ids 2>/dev/null
            scancel --quiet --user=root 2>/dev/null
            for ((i = 0; i < 50; i++)); do
                [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
                sleep 0.1
            done
        fi
    fi

    # Step daemons and their job processes, found before slurmd goes.
    local jobtree=
    # shellcheck disable=SC2046
    jobtree=$(_slurm_cluster_tree $(_slurm_cluster_job_pids "$dir"))

    if [[ -n ${SLURM_CLUSTER_CTLD_PID:-}${SLURM_CLUSTER_SLURMD_PID:-} ]]; then
        _slurm_cluster_stop_daemons
    fi
    [[ -n $jobtree ]] && _slurm_cluster_term_kill "$jobtree" 2
    # Any slurmstepd that appeared meanwhile.
    # shellcheck disable=SC2046
    jobtree=$(_slurm_cluster_tree $(_slurm_cluster_job_pids "$dir"))
    [[ -n $jobtree ]] && _slurm_cluster_term_kill "$jobtree" 1
    _slurm_cluster_term_kill "${SLURM_CLUSTER_PIDS[*]}" 5
    return 0
}
