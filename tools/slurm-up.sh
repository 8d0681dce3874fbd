#!/usr/bin/env bash
# A one-node Slurm cluster on this host, on loopback, for the workflow's cluster test and soak.
#
#   sudo tools/slurm-up.sh        # installs Debian's slurm-wlm + munge if missing, then starts them
#
# No accounting database: the executor plugin reads job states with `squeue` (profiles/slurm-local),
# so completed jobs must stay visible to squeue: MinJobAge is an hour (the plugin's squeue mode needs
# at least 3 × its first status-check interval). Idempotent: a node already idle is left alone, and a
# slurm.conf this script did not write is never overwritten. Exits non-zero, saying why, if the node
# does not come up idle.
set -euo pipefail

MARK="# written by incline tools/slurm-up.sh"
CONF=/etc/slurm/slurm.conf
PARTITION=local
WAIT_S=${SLURM_UP_WAIT_S:-60}

die() { echo "slurm-up: $*" >&2; exit 1; }
say() { echo "slurm-up: $*"; }

node_state() { sinfo -h -N -p "$PARTITION" -o %t 2>/dev/null | head -n1; }

if command -v sinfo >/dev/null && [ "$(node_state)" = idle ]; then
    say "node $(hostname -s) is already idle in partition '$PARTITION'"
    exit 0
fi

[ "$(id -u)" -eq 0 ] || die "needs root (packages, /etc/slurm, daemons); run it with sudo"

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    command -v apt-get >/dev/null || die "slurm-wlm and munge are missing and there is no apt-get to install them"
    say "installing slurm-wlm and munge with apt-get"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >/dev/null || die "apt-get update failed"
    apt-get install -y -q --no-install-recommends slurm-wlm munge >/dev/null \
        || die "apt-get install slurm-wlm munge failed"
fi

# munge: the key comes with the package; munged refuses to start without its socket folder.
[ -s /etc/munge/munge.key ] || { mungekey --create --force >/dev/null && chown munge:munge /etc/munge/munge.key; } \
    || die "no munge key at /etc/munge/munge.key and mungekey could not create one"
install -d -o munge -g munge -m 0755 /run/munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    runuser -u munge -- /usr/sbin/munged || die "munged did not start (see /var/log/munge/munged.log)"
    sleep 1
    munge -n | unmunge >/dev/null 2>&1 || die "munged is not answering on /run/munge"
fi

host=$(hostname -s)
if [ -e "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    die "$CONF exists and was not written by this script; not touching a real cluster's config"
fi
# The node line as slurmd itself measures it (CPUs, sockets, cores, RealMemory), so the node is never
# drained for claiming more than the machine has.
node=$(slurmd -C | head -n1) || die "slurmd -C could not read this machine's CPUs and memory"
case "$node" in NodeName=*) ;; *) die "unexpected 'slurmd -C' output: $node" ;; esac
install -d -m 0755 /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
cat >"$CONF.new" <<EOF
$MARK
ClusterName=incline
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=3600
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=10
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=$PARTITION Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
if [ -e "$CONF" ] && cmp -s "$CONF" "$CONF.new"; then
    rm "$CONF.new"
    changed=0
else
    mv "$CONF.new" "$CONF"
    changed=1
fi

running() { [ -s "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }
if running /run/slurmctld.pid && [ "$changed" -eq 1 ]; then
    scontrol reconfigure || die "scontrol reconfigure failed (see /var/log/slurm/slurmctld.log)"
fi
running /run/slurmctld.pid || slurmctld || die "slurmctld did not start (see /var/log/slurm/slurmctld.log)"
running /run/slurmd.pid || slurmd || die "slurmd did not start (see /var/log/slurm/slurmd.log)"

for _ in $(seq "$WAIT_S"); do
    state=$(node_state || true)
    case "$state" in
        idle) say "node $host is idle in partition '$PARTITION' ($node)"; exit 0 ;;
        down*|drain*|drng*|inval*) scontrol update NodeName="$host" State=RESUME 2>/dev/null || true ;;
    esac
    sleep 1
done
die "node $host is '${state:-unknown}' after ${WAIT_S} s, not idle (see /var/log/slurm/slurmd.log and slurmctld.log)"
