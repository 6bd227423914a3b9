#!/usr/bin/env bash
# graspscope: tests/cluster/local_slurm.sh — a one-node Slurm cluster on this machine, for tests.
# Source it, then: start_local_slurm DIR (generates a munge key, slurm.conf and state folders
# under DIR, starts munged, slurmctld and slurmd as root, exports SLURM_CONF) and
# stop_local_slurm (stops the three daemons by their pid files). Nothing outside DIR is
# written, and the system's munge key and /etc/slurm are left alone.
#
# Why each setting: proctrack/linuxproc and task/none need no cgroup mounts (CI containers often
# have none); accounting off (no slurmdbd); the node line is what `slurmd -C` reports, so the
# node never drains for "low CPU count"; AuthInfo points every daemon and client at our own
# munged socket; ports are picked free so a real cluster on the machine is not disturbed.

# A port nothing listens on: the kernel's pick through python3, else a random high one.
free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])' \
    2>/dev/null || echo $((20000 + RANDOM % 20000))
}

start_local_slurm() {
  local dir=$1
  SLURM_TEST_DIR=$dir
  mkdir -p "$dir"/{munge,state,spool,log,jobs}
  chmod 700 "$dir" "$dir/munge"
  # A key of our own: 1024 random bytes, owned by root (munged runs as root here), mode 0400.
  head -c 1024 /dev/urandom >"$dir/munge/munge.key"
  chmod 400 "$dir/munge/munge.key"
  local sock=$dir/munge/munge.socket
  munged --force --socket="$sock" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed" || { echo "munged failed to start"; return 1; }
  local host node ctld slurmd_port
  host=$(hostname -s)
  node=$(slurmd -C | head -1)  # "NodeName=HOST CPUs=2 ... RealMemory=M"
  ctld=$(free_port)
  slurmd_port=$(free_port)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=graspscope-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=300
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$SLURM_CONF" || { echo "slurmctld failed; log:"; cat "$dir/log/slurmctld.log"; return 1; }
  slurmd -f "$SLURM_CONF" || { echo "slurmd failed; log:"; cat "$dir/log/slurmd.log"; return 1; }
  # Ready when the node is idle (slurmd registered with slurmctld).
  local i
  for i in $(seq 1 60); do
    if sinfo -h -o '%T' 2>/dev/null | grep -q '^idle'; then return 0; fi
    sleep 1
  done
  echo "the local Slurm node never became idle:"
  sinfo 2>&1
  tail -20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log"
  return 1
}

# Stops a daemon by its pid file and waits for it to go (at most 20 s, then SIGKILL).
stop_by_pidfile() {
  local file=$1 pid i
  [[ -s $file ]] || return 0
  pid=$(cat "$file")
  kill "$pid" 2>/dev/null || return 0
  for i in $(seq 1 40); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.5
  done
  kill -9 "$pid" 2>/dev/null || true
}

stop_local_slurm() {
  [[ -n ${SLURM_TEST_DIR:-} ]] || return 0
  stop_by_pidfile "$SLURM_TEST_DIR/slurmd.pid"
  stop_by_pidfile "$SLURM_TEST_DIR/slurmctld.pid"
  stop_by_pidfile "$SLURM_TEST_DIR/munge/munged.pid"
}

# Waits until none of the given job ids is pending or running (at most $2 seconds).
wait_for_jobs() {
  local timeout=$1
  shift
  local ids
  ids=$(IFS=,; echo "$*")
  local t
  for ((t = 0; t < timeout; t += 2)); do
    if [[ -z $(squeue -h -j "$ids" -o '%i' 2>/dev/null) ]]; then return 0; fi
    sleep 2
  done
  echo "jobs $ids still queued after $timeout s:"
  squeue
  return 1
}
