#!/usr/bin/env bash
# slurm_cluster.sh start|stop DIR: a single-node Slurm cluster on localhost for tests (Debian 12: slurm-wlm
# 22.05 and munge; no systemd, no cgroups), written from ../shared/reference/slurm-single-node.sh.
#
#   start DIR  every file under DIR (a fresh munge key and socket, slurm.conf, state, spool, logs); two free
#              TCP ports picked for slurmctld and slurmd, so it does not clash with another cluster; munged,
#              slurmctld and slurmd started in the background with their PIDs in DIR/pids; waits (at most
#              90 s) until the node is idle, then writes DIR/env (`. DIR/env` sets SLURM_CONF for sbatch,
#              squeue, scontrol). On any failure: stops what it started, prints the logs' tails, exit 1.
#   stop DIR   asks the daemons to exit (scontrol shutdown), then ends each by its PID (TERM, then KILL).
#              Safe to call twice, or after a failed start. Callers: trap '... stop DIR' EXIT.
# Runs as root (munged --force) or as one ordinary user.
set -u
cmd=${1:-}; T=${2:-}
[ -n "$cmd" ] && [ -n "$T" ] || { echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; }

stop() {
  [ -f "$T/etc/slurm.conf" ] && SLURM_CONF=$T/etc/slurm.conf timeout 10 scontrol shutdown >/dev/null 2>&1
  [ -f "$T/pids" ] || return 0
  local name pid i
  # slurmd and slurmctld first, munged (which they authenticate with) last.
  for name in slurmd slurmctld munged; do
    pid=$(awk -v n="$name" '$1 == n { print $2 }' "$T/pids")
    [ -n "$pid" ] || continue
    for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; [ "$i" = 25 ] && kill "$pid" 2>/dev/null; sleep 0.2; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null
  done
  rm -f "$T/pids"
  return 0
}

logs() {
  local f
  for f in "$T"/log/* "$T"/munge/munged.log; do
    [ -s "$f" ] && { echo "--- $f"; tail -15 "$f"; }
  done
}

die() { echo "slurm_cluster.sh: $*" >&2; logs >&2; stop; exit 1; }

start() {
  command -v munged >/dev/null && command -v slurmctld >/dev/null && command -v slurmd >/dev/null ||
    { echo "slurm_cluster.sh: munged, slurmctld or slurmd not installed (Debian packages munge, slurm-wlm)" >&2; exit 1; }
  mkdir -p "$T/munge" "$T/etc" "$T/state" "$T/spool" "$T/log" || exit 1
  chmod 755 "$T" "$T/munge"  # the socket's folder must be traversable by all
  : >"$T/pids"
  local me force= msock ports ctld_port slurmd_port mem cpus state i
  me=$(id -un)
  [ "$(id -u)" = 0 ] && force=--force  # munged refuses root without it

  dd if=/dev/urandom of="$T/munge/munge.key" bs=1 count=1024 status=none || die "cannot write a munge key"
  chmod 400 "$T/munge/munge.key"
  msock=$T/munge/munge.socket.2
  munged -F $force --socket="$msock" --key-file="$T/munge/munge.key" --pid-file="$T/munge/munged.pid" \
    --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed" </dev/null >"$T/log/munged.out" 2>&1 &
  echo "munged $!" >>"$T/pids"
  for i in $(seq 50); do [ -S "$msock" ] && break; sleep 0.1; done
  munge -S "$msock" -n 2>/dev/null | unmunge -S "$msock" >/dev/null 2>&1 || die "munged does not answer on $msock"

  ports=$(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])') || die "cannot pick free ports"
  read -r ctld_port slurmd_port <<<"$ports"
  mem=$(($(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo) - 1024))  # total minus 1 GiB, in MiB
  cpus=$(nproc)
  cat >"$T/etc/slurm.conf" <<EOF
ClusterName=orogentest
SlurmctldHost=localhost
SlurmUser=$me
SlurmdUser=$me
MailProg=/bin/true
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$msock
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SchedulerType=sched/backfill
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$T/etc/slurm.conf
  slurmctld -D -f "$SLURM_CONF" </dev/null >"$T/log/slurmctld.out" 2>&1 &
  echo "slurmctld $!" >>"$T/pids"
  slurmd -D -N localhost -f "$SLURM_CONF" </dev/null >"$T/log/slurmd.out" 2>&1 &
  echo "slurmd $!" >>"$T/pids"
  state=
  for i in $(seq 180); do
    state=$(sinfo -h -N -o %t 2>/dev/null | head -1)
    [ "$state" = idle ] && break
    for name in slurmctld slurmd; do
      kill -0 "$(awk -v n=$name '$1 == n { print $2 }' "$T/pids")" 2>/dev/null || die "$name exited"
    done
    sleep 0.5
  done
  [ "$state" = idle ] || die "the node is '$state', not idle, after 90 s"
  echo "export SLURM_CONF=$SLURM_CONF" >"$T/env"
}

case $cmd in
  start) start ;;
  stop) stop ;;
  *) echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
