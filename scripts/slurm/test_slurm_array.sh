#!/bin/bash
# Starts a single-node Slurm on localhost (munged, slurmctld, slurmd), submits a 4-task
# array over a small sweep with scripts/slurm/wheeltwin_array.sbatch, waits, merges, checks
# the merged results equal a local batch's, and stops the daemons it started (by PID).
# Installs Debian's slurmctld slurmd slurm-client munge when missing (needs root).
# usage: test_slurm_array.sh WHEELTWIN SWEEP.yaml (in a scratch folder)
# See /work/shared/reference/slurm-single-node.md for what this relies on.
set -euo pipefail
wt=$(readlink -f "$1")
sweep=$(readlink -f "$2")
here=$(cd "$(dirname "$0")" && pwd)
work=$(pwd)/slurm_test
rm -rf "$work"
mkdir -p "$work"/{state,spool,log,run}

if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP-REASON: needs root to install and start Slurm"; exit 1
fi
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v sbatch >/dev/null ||
   ! command -v munged >/dev/null; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -q slurmctld slurmd slurm-client munge >"$work/log/apt.log" 2>&1 ||
    { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q slurmctld slurmd slurm-client munge >>"$work/log/apt.log" 2>&1; } ||
    { echo "FAIL: cannot install Slurm (see $work/log/apt.log)"; tail -5 "$work/log/apt.log"; exit 1; }
fi

pids=()
stop_daemons() {
  # each daemon by the PID in its pid file, newest first; wait on the process state
  for f in "$work/run/slurmd.pid" "$work/run/slurmctld.pid" "$work/run/munged.pid"; do
    [ -s "$f" ] || continue
    p=$(cat "$f")
    kill "$p" 2>/dev/null || true
    for _ in $(seq 50); do
      s=$(ps -o stat= -p "$p" 2>/dev/null || true)
      case "$s" in "" | Z*) break ;; esac
      sleep 0.1
    done
  done
}
trap stop_daemons EXIT

# munge (unless one already answers): its socket folder owned by munge, run as munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  mkdir -p /run/munge
  chown munge:munge /run/munge
  rm -f /run/munge/munged.wt.pid
  runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/munged.wt.pid --force
  for _ in $(seq 50); do [ -s /run/munge/munged.wt.pid ] && break; sleep 0.1; done
  cp /run/munge/munged.wt.pid "$work/run/munged.pid"
fi
munge -n | unmunge >/dev/null || { echo "FAIL: munge does not work"; exit 1; }

# a one-node cluster on 127.0.0.1 without cgroups or accounting
cpus=$(nproc)
mem_mb=$(( $(awk '/MemAvailable/ {print $2}' /proc/meminfo) / 1024 * 9 / 10 ))
host=$(hostname -s)
cat > "$work/slurm.conf" <<CONF
ClusterName=wheeltwin
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus Sockets=1 CoresPerSocket=$cpus ThreadsPerCore=1 RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  [ "$(sinfo -h -o %t 2>/dev/null | head -1)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %t | head -1)" = idle ] || { echo "FAIL: the node did not become idle"; sinfo; tail "$work/log/slurmctld.log"; exit 1; }

# the array, the merge and the local reference
out=$work/array_out
WHEELTWIN=$wt sbatch --wait --array=0-3 --chdir="$work" --output="$work/log/task-%a.log" \
  "$here/wheeltwin_array.sbatch" "$out" "$sweep" ||
  { echo "FAIL: the array job failed"; cat "$work"/log/task-*.log; exit 1; }
ls "$out"/results.shard-*-of-4.json | wc -l | grep -qx 4 || { echo "FAIL: not 4 shard results"; exit 1; }
"$wt" merge "$out" || { echo "FAIL: merge found gaps or duplicates"; exit 1; }
"$wt" batch "$sweep" --out "$work/local" --jobs 2 -q
cmp "$out/results.csv" "$work/local/results.csv" || { echo "FAIL: merged array results differ from a local batch"; exit 1; }
cmp "$out/points.csv" "$work/local/points.csv" || { echo "FAIL: merged points differ"; exit 1; }
echo "PASS: 4-task Slurm array merged equals the local batch"
