#!/usr/bin/env bash
# A throwaway one-node Slurm cluster on this machine (munged, slurmctld and slurmd run directly,
# no systemd, nothing in /etc touched): every file -- munge key and socket, slurm.conf, state,
# spool, pid files and logs -- lives under one state folder DIR. Needs root (slurmd launches
# jobs as their submitting user) and the Debian packages slurm-wlm and munge.
#
# Usage: tools/slurm-local.sh start [DIR]   # prints `export SLURM_CONF=DIR/slurm.conf`
#        tools/slurm-local.sh stop  [DIR]   # stops the daemons DIR started, removes DIR
#   eval "$(tools/slurm-local.sh start)"; sbatch --wrap hostname; tools/slurm-local.sh stop
#
# DIR defaults to ${TMPDIR:-/tmp}/mapray-slurm-$(id -u). start exits 3 when a daemon cannot
# start here (one line on stderr names it, its last error and its log, kept in DIR), so a test
# can skip rather than fail.
# SLURM_LOCAL_PORT (default 6817) picks slurmctld's port; slurmd takes the next one.
set -euo pipefail

cmd=${1:-}
dir=${2:-${TMPDIR:-/tmp}/mapray-slurm-$(id -u)}
daemons=(munged slurmctld slurmd)

say() { echo "slurm-local: $*" >&2; }
# The daemons live in /usr/sbin, which a non-login root shell may lack in PATH.
bin() { type -P "$1" || echo "/usr/sbin/$1"; }
# Refuses to go on with a DIR that holds other things: start and stop remove DIR.
check_ours() {
  [[ ! -e $dir || -e $dir/munge.key || -z $(ls -A "$dir") ]] ||
    { say "$dir is not a slurm-local folder (no munge.key); leaving it alone"; exit 1; }
}
alive() { [[ -s $dir/$1.pid ]] && kill -0 "$(< "$dir/$1.pid")" 2> /dev/null; }

# Whether any of the pids still runs; a zombie has exited (it only waits for init to reap it).
running() {
  local p
  for p; do
    [[ -e /proc/$p && $(awk '{ print $3 }' "/proc/$p/stat" 2> /dev/null) != Z ]] && return 0
  done
  return 1
}

# Stops the jobs and daemons of DIR.
halt() {
  local d i
  # Cancel the jobs first: a job's slurmstepd and its programs outlive slurmd.
  if alive slurmctld; then
    export SLURM_CONF=$dir/slurm.conf
    squeue -h -o %A | xargs -r scancel 2> /dev/null || true
    for ((i = 0; i < 50; ++i)); do
      [[ -n $(squeue -h -t R,CG 2> /dev/null) ]] || break
      sleep 0.2
    done
  fi
  # SIGTERM all, wait up to 10 s, then SIGKILL. The pids are read first: a daemon deletes its
  # pid file before it has exited.
  local pids=()
  for d in "${daemons[@]}"; do alive "$d" && pids+=("$(< "$dir/$d.pid")"); done
  kill "${pids[@]}" 2> /dev/null || true
  for ((i = 0; i < 50; ++i)); do running "${pids[@]}" || break; sleep 0.2; done
  kill -9 "${pids[@]}" 2> /dev/null || true
}

# Reports on one line which daemon failed, its last error and its log (DIR is kept for the log,
# the next start or stop removes it), stops what it started, exits 3.
fail() {
  local why
  # The PMIx errors are noise: Debian's mpi/pmix plugins load without libpmix and are unused.
  why=$(grep -hiE 'fatal|error' "$dir/$1.log" 2> /dev/null | grep -v -i pmix | tail -n 1 |
    sed -E 's/^\[[^]]*\] //') || true
  say "cannot start $1: $2${why:+: $why} (log: $dir/$1.log)"
  halt
  exit 3
}

start() {
  local d
  for d in "${daemons[@]}"; do
    alive "$d" && { say "$d of $dir already runs; stop it first"; exit 1; }
  done
  check_ours
  rm -rf "$dir"
  # munged wants its socket's folder searchable by all and writable by no one else.
  mkdir -p "$dir"/{state,spool}
  chmod 0755 "$dir"
  local host port user mem
  host=$(hostname -s) port=${SLURM_LOCAL_PORT:-6817} user=$(id -un)
  mem=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.95 }' /proc/meminfo)

  # A fresh key of our own: the system's /etc/munge/munge.key is neither used nor changed.
  if command -v mungekey > /dev/null; then
    mungekey --create --keyfile="$dir/munge.key"
  else
    dd if=/dev/urandom of="$dir/munge.key" bs=1 count=1024 status=none
  fi
  chmod 0400 "$dir/munge.key"
  # --force makes munged warn, not quit, on odd permissions up the path (e.g. a CI's TMPDIR).
  "$(bin munged)" --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" \
    2>> "$dir/munged.log" || fail munged "it exited with status $?"
  wait_for munged test -S "$dir/munge.socket"

  # NodeAddr/SlurmctldHost addresses avoid relying on the host name resolving (containers).
  # The short scheduler intervals make a job start within about a second of becoming eligible.
  cat > "$dir/slurm.conf" <<EOF
ClusterName=mapray-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
AuthType=auth/munge
# cred_expire=5 (the least allowed): a requeued job waits cred_expire + 1 s, not 121 s.
AuthInfo=socket=$dir/munge.socket,cred_expire=5
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=$(type -P true)
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_interval=1,bf_interval=1
# Trust the CPUs and memory below rather than drain the node if the hardware reads differently.
SlurmdParameters=config_overrides
ReturnToService=2
SlurmdTimeout=30
MessageTimeout=10
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  "$(bin slurmctld)" -f "$dir/slurm.conf" 2>> "$dir/slurmctld.log" ||
    fail slurmctld "it exited with status $?"
  export SLURM_CONF=$dir/slurm.conf
  wait_for slurmctld ctld_up
  "$(bin slurmd)" -f "$dir/slurm.conf" -N "$host" 2>> "$dir/slurmd.log" ||
    fail slurmd "it exited with status $?"
  wait_for slurmd node_idle
  echo "export SLURM_CONF=$dir/slurm.conf"
}

ctld_up() { scontrol ping | grep -q UP; }
node_idle() { [[ $(sinfo -h -N -o %t) == idle ]]; }

# Waits up to 30 s for the command after $1 to succeed, failing daemon $1 if it dies first.
wait_for() {
  local i d=$1
  shift
  for ((i = 0; i < 150; ++i)); do
    "$@" 2> /dev/null && return 0
    alive "$d" || { sleep 0.2; alive "$d" || fail "$d" "it died while starting"; }
    sleep 0.2
  done
  fail "$d" "not ready after 30 s"
}

case $cmd in
  start) start ;;
  stop) check_ours; halt; rm -rf "$dir" ;;
  *) say "usage: $0 start|stop [DIR]"; exit 2 ;;
esac
