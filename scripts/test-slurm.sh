#!/usr/bin/env bash
# `make test-slurm`: runs `repro slurm` on a real one-node SLURM cluster on
# this machine and checks that the merged result of a 4-shard job array is
# bit-identical to a local single run.
#
# INSTALLS PACKAGES: Debian's slurm-wlm (slurmctld, slurmd, slurm-client) and
# munge, with apt-get, when they are missing; needs root. Known to work with
# Debian 12's slurm 22.05 and no systemd. Daemons: munged (unless one already
# answers), slurmctld and slurmd are started by hand in the foreground
# (`-D -f CONF`) in the background, with a throw-away config, state and spool
# below a temporary directory; on exit the script cancels its jobs and stops
# exactly the daemons it started, by PID.
#
# Usage: scripts/test-slurm.sh [path/to/repro]   (default target/release/repro)
# Environment: TEST_SLURM_TIMEOUT (seconds to wait for the jobs, default 300),
# TEST_SLURM_TARGET (default fig4), TEST_SLURM_KEEP=1 keeps the temp dir.
set -euo pipefail
cd "$(dirname "$0")/.."
started=$(date +%s)
repro=$(realpath "${1:-target/release/repro}")
target=${TEST_SLURM_TARGET:-fig4}
timeout=${TEST_SLURM_TIMEOUT:-300}
shards=4

say() { echo "test-slurm: $*"; }
die() { echo "test-slurm: FAILED: $*" >&2; exit 1; }
[[ -x $repro ]] || die "no repro binary at $repro (make builds it)"

# --- packages ---------------------------------------------------------------
need=()
for cmd in slurmctld slurmd sbatch munged; do
    command -v "$cmd" >/dev/null || need+=("$cmd")
done
if ((${#need[@]})); then
    [[ $(id -u) == 0 ]] || die "${need[*]} missing, and installing them needs root"
    echo "=================================================================="
    echo "test-slurm: INSTALLING SYSTEM PACKAGES with apt-get (missing: ${need[*]}):"
    echo "test-slurm:   slurm-wlm (slurmctld slurmd slurm-client) munge"
    echo "=================================================================="
    # Keep the packages' init scripts from starting daemons this script
    # would not own: policy-rc.d says no for the length of the install.
    (
        policy=/usr/sbin/policy-rc.d
        if [[ ! -e $policy ]]; then
            printf '#!/bin/sh\nexit 101\n' >"$policy"
            chmod +x "$policy"
            trap 'rm -f "$policy"' EXIT
        fi
        apt-get update -q
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge
    )
    say "installed: $(dpkg-query -W -f='${Package} ${Version}, ' slurmctld slurmd slurm-client munge)"
fi
[[ $(id -u) == 0 ]] || die "the daemons run as root here; run as root"

# --- scratch and cleanup ------------------------------------------------------
tmp=$(mktemp -d /tmp/repro-test-slurm.XXXXXX)
pids=()
jobs_submitted=()
cleanup() {
    local rc=$?
    if ((${#jobs_submitted[@]})); then
        scancel "${jobs_submitted[@]}" 2>/dev/null || true
        for _ in $(seq 20); do
            [[ -z $(squeue -h -j "$(IFS=,; echo "${jobs_submitted[*]}")" 2>/dev/null) ]] && break
            sleep 0.5
        done
    fi
    # Stop what we started, last first, by PID only.
    for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
        kill "${pids[i]}" 2>/dev/null || true
        wait "${pids[i]}" 2>/dev/null || true
    done
    if ((rc != 0)); then
        echo "test-slurm: logs kept in $tmp" >&2
        for f in "$tmp"/*.log "$tmp"/work/logs/*; do
            [[ -f $f ]] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }
        done
    elif [[ ${TEST_SLURM_KEEP:-0} != 1 ]]; then
        rm -rf "$tmp"
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# wait_for SECONDS DESCRIPTION COMMAND...: polls COMMAND until it succeeds.
wait_for() {
    local limit=$1 what=$2
    shift 2
    for _ in $(seq $((limit * 2))); do
        "$@" >/dev/null 2>&1 && return 0
        sleep 0.5
    done
    die "timed out after ${limit} s waiting for $what"
}

# --- munge --------------------------------------------------------------------
munge_works() { munge -n | unmunge; }
if munge_works >/dev/null 2>&1; then
    say "munged already running; using it (not stopping it)"
else
    install -d -o munge -g munge -m 0755 /run/munge
    install -d -o munge -g munge -m 0700 /var/lib/munge /var/log/munge /etc/munge
    if [[ ! -s /etc/munge/munge.key ]]; then
        say "creating a munge key /etc/munge/munge.key"
        dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    fi
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
    setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground \
        >"$tmp/munged.log" 2>&1 &
    pids+=($!)
    wait_for 20 munged munge_works
    say "started munged (pid ${pids[-1]})"
fi

# --- slurm --------------------------------------------------------------------
host=$(hostname -s)
free_port() {
    local p=$1
    while (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; do p=$((p + 1)); done
    echo "$p"
}
ctld_port=$(free_port 6817)
slurmd_port=$(free_port $((ctld_port + 1)))
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
# Written by scripts/test-slurm.sh for one run; cgroup-free plugins.
ClusterName=repro-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=repro Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
say "started slurmctld (pid ${pids[-1]}, port $ctld_port)"
wait_for 30 slurmctld scontrol ping
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
say "started slurmd (pid ${pids[-1]}, port $slurmd_port) on node $host"
node_idle() { sinfo -h -n "$host" -o %T | grep -qx idle; }
wait_for 60 "node $host to be idle" node_idle

# --- the sharded run ------------------------------------------------------------
say "submitting $target at quick quality as $shards shards"
"$repro" slurm "$target" --shards "$shards" --quality quick \
    --work "$tmp/work" --out "$tmp/merged" | tee "$tmp/submit.txt"
array=$(awk '/^shards job /{print $3}' "$tmp/submit.txt")
merge=$(awk '/^merge job /{print $3}' "$tmp/submit.txt")
[[ -n $array && -n $merge ]] || die "repro slurm printed no job ids"
jobs_submitted=("$array" "$merge")

state() { scontrol show job "$1" -o | grep -o 'JobState=[A-Z_]*' | sort -u | cut -d= -f2 | paste -sd,; }
deadline=$(($(date +%s) + timeout))
while :; do
    s=$(state "$merge")
    case $s in
        COMPLETED) break ;;
        PENDING | RUNNING | CONFIGURING | COMPLETING) ;;
        *) die "merge job $merge ended $s (shards: $(state "$array"))" ;;
    esac
    (($(date +%s) < deadline)) || die "jobs not done after $timeout s (merge $s, shards $(state "$array"))"
    sleep 1
done
say "shards job $array: $(state "$array"); merge job $merge: COMPLETED"
jobs_submitted=()

# --- the local run and the comparison --------------------------------------------
"$repro" run "$target" --quality quick --out "$tmp/local"
for ext in summary.yaml csv svg png hash; do
    cmp "$tmp/local/$target.$ext" "$tmp/merged/$target.$ext" ||
        die "$target.$ext of the SLURM merge differs from the local run"
done
say "PASSED: merged $target from $shards SLURM shards is bit-identical to the local run" \
    "(summary, csv, svg, png, hash) in $(($(date +%s) - started)) s"
