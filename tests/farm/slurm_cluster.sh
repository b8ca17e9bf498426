#!/bin/bash
# tests/farm/slurm_cluster.sh start|stop DIR — a throwaway single-node Slurm cluster (munged, slurmctld,
# slurmd) on 127.0.0.1 with all state under DIR (see shared docs farm-notes: no systemd, no accounting,
# RequeueExit=75, batch_sched_delay=0). `start` writes DIR/env.sh (exports SLURM_CONF). `stop` cancels
# the cluster's jobs, waits, then stops exactly the daemons whose pids are in DIR's pid files.
# Ports: SLURM_LOCAL_PORT (default 6817) and +1.
set -u
CMD=$1 DIR=$2
PORT=${SLURM_LOCAL_PORT:-6817}
CONF=$DIR/slurm.conf
NODE=$(hostname -s)

port_busy() { (exec 3<>/dev/tcp/127.0.0.1/$1) 2>/dev/null; }

start() {
  mkdir -p "$DIR"/{state,spool,log,munge} && chmod 0755 "$DIR" "$DIR/munge"
  if port_busy "$PORT" || port_busy $((PORT + 1)); then echo "ports $PORT/$((PORT + 1)) are in use (set SLURM_LOCAL_PORT)"; return 1; fi
  [ -f "$DIR/munge/munge.key" ] || mungekey --create --keyfile="$DIR/munge/munge.key" >/dev/null 2>&1 ||
    dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 2>/dev/null
  chown root:root "$DIR/munge/munge.key" && chmod 0600 "$DIR/munge/munge.key"
  cat >"$CONF" <<CONF
ClusterName=md3rci
SlurmctldHost=localhost
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/munge/munge.socket
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/log/jobcomp.txt
SchedulerParameters=batch_sched_delay=0,kill_invalid_depend
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
RequeueExit=75
MinJobAge=3600
KillWait=2
MaxArraySize=100001
MailProg=/bin/true
NodeName=$NODE NodeAddr=127.0.0.1 NodeHostname=$NODE CPUs=$(nproc) RealMemory=1024 State=UNKNOWN
PartitionName=ci Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
CONF
  echo "export SLURM_CONF=$CONF" >"$DIR/env.sh"
  export SLURM_CONF=$CONF
  munged --force --socket="$DIR/munge/munge.socket" --key-file="$DIR/munge/munge.key" --pid-file="$DIR/munged.pid" \
    --log-file="$DIR/log/munged.log" --seed-file="$DIR/munge/munge.seed" || { echo "munged did not start"; return 1; }
  slurmctld -c -f "$CONF" || { echo "slurmctld did not start"; return 1; }
  local i
  for ((i = 0; i < 100; ++i)); do scontrol ping 2>/dev/null | grep -q UP && break; sleep 0.1; done
  slurmd -f "$CONF" -N "$NODE" || { echo "slurmd did not start"; return 1; }
  for ((i = 0; i < 150; ++i)); do
    case $(sinfo -h -N -n "$NODE" -o %T 2>/dev/null) in idle*) echo "slurm up: SLURM_CONF=$CONF"; return 0 ;; esac
    sleep 0.1
  done
  echo "node $NODE never became idle"; tail -5 "$DIR/log/slurmctld.log" "$DIR/log/slurmd.log"; return 1
}

stop() {
  export SLURM_CONF=$CONF
  if [ -f "$DIR/slurmctld.pid" ] && kill -0 "$(cat "$DIR/slurmctld.pid")" 2>/dev/null; then
    scancel --full -u root 2>/dev/null
    local i
    for ((i = 0; i < 100; ++i)); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.1; done
  fi
  local p
  for p in slurmd slurmctld munged; do
    [ -f "$DIR/$p.pid" ] || continue
    local pid
    pid=$(cat "$DIR/$p.pid")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid"
      for ((i = 0; i < 50; ++i)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
    fi
    rm -f "$DIR/$p.pid"
  done
}

case $CMD in
  start) start ;;
  stop) stop ;;
  *) echo "usage: $0 start|stop DIR"; exit 2 ;;
esac
