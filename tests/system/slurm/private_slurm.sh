#!/usr/bin/env bash
# A private single-node SLURM (Debian's slurm-wlm 22.05 + munge) in one folder, on loopback,
# with nothing under /etc changed (see /work/shared/notes/slurm.md for how it behaves).
#   private_slurm.sh start DIR   starts munged, slurmctld and slurmd with everything under DIR
#                                (which must not exist yet) and waits for the node to be idle;
#                                prints the SLURM_CONF to export. Exit 77: SLURM cannot start
#                                here (not installed, or the daemons do not come up as root).
#   private_slurm.sh stop DIR    cancels every job, stops the daemons by their PID files
#                                (TERM, then KILL after 10 s), kills leftover slurmstepd by PID,
#                                and removes DIR.
# Ports: MUSCLE_EMG_SLURM_PORTS="CTLD SLURMD" (default: two free ports chosen by the kernel).
set -euo pipefail
action=${1:?usage: private_slurm.sh start|stop DIR}
dir=${2:?usage: private_slurm.sh start|stop DIR}

skip() {
  echo "SLURM cannot start here: $*" >&2
  exit 77
}
# Installed and root, but a daemon does not come up: a failure, not a skip.
fail() {
  echo "private_slurm.sh: $*" >&2
  exit 1
}

# Processes whose executable is slurmstepd and whose environment or command line names DIR:
# found by PID under /proc, never by name alone (another SLURM on the machine is left alone).
stepd_pids() {
  local p
  for p in /proc/[0-9]*; do
    [ "$(readlink "$p/exe" 2>/dev/null)" = /usr/sbin/slurmstepd ] || continue
    if tr '\0' '\n' <"$p/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$dir/slurm.conf" ||
      tr '\0' ' ' <"$p/cmdline" 2>/dev/null | grep -qF "$dir/"; then
      echo "${p#/proc/}"
    fi
  done
}

stop_pidfile() {
  local file=$1 pid i
  [ -s "$file" ] || return 0
  pid=$(cat "$file")
  kill -TERM "$pid" 2>/dev/null || return 0
  for i in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
}

if [ "$action" = stop ]; then
  [ -d "$dir" ] || exit 0
  export SLURM_CONF=$dir/slurm.conf
  if [ -f "$SLURM_CONF" ]; then
    scancel --full --quiet $(squeue -h -o %i 2>/dev/null) 2>/dev/null || true
  fi
  stop_pidfile "$dir/run/slurmd.pid"
  stop_pidfile "$dir/run/slurmctld.pid"
  for pid in $(stepd_pids); do kill -KILL "$pid" 2>/dev/null || true; done
  stop_pidfile "$dir/munge-run/munged.pid"
  rm -rf "$dir"
  exit 0
fi

[ "$action" = start ] || { echo "usage: private_slurm.sh start|stop DIR" >&2; exit 2; }
for exe in slurmctld slurmd munged mungekey sbatch; do
  command -v "$exe" >/dev/null || skip "$exe is not installed (scripts/setup --test-deps installs slurmctld slurmd slurm-client munge)"
done
[ "$(id -u)" -eq 0 ] || skip "this private SLURM runs its daemons as root (SlurmUser=root)"
[ ! -e "$dir" ] || { echo "private_slurm.sh: $dir exists already" >&2; exit 2; }
mkdir -p "$dir"/{munge,munge-run,run,state,spool,log,tmp}
# munged's socket directory and every directory above it must be a+x; the key's directory 0700.
chmod 755 "$dir" "$dir/munge-run"
chmod 700 "$dir/munge"
dirs=$dir
while [ "$dirs" != / ]; do
  dirs=$(dirname "$dirs")
  # Not a skip: the caller chose DIR (test_slurm.sh: under /tmp), a skip would hide the test.
  [ -x "$dirs" ] && [ "$(stat -c %A "$dirs" | cut -c10)" != - ] || fail "munged needs a+x on $dirs (put DIR elsewhere)"
done

if [ -n "${MUSCLE_EMG_SLURM_PORTS:-}" ]; then
  read -r ctld_port slurmd_port <<<"$MUSCLE_EMG_SLURM_PORTS"
else
  read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
fi

mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null
munged --socket="$dir/munge-run/munge.socket.2" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge-run/munged.pid" --seed-file="$dir/munge/munged.seed" \
  --log-file="$dir/log/munged.log" || fail "munged did not start: $(tail -n 3 "$dir/log/munged.log" 2>/dev/null)"

hardware=$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]* //')
cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$hardware")
cat >"$dir/slurm.conf" <<CONF
ClusterName=muscle-emg-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge-run/munge.socket.2
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=pmix
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
TmpFS=$dir/tmp
PlugStackConfig=$dir/plugstack.conf
KillWait=10
MinJobAge=5
SchedulerParameters=batch_sched_delay=0
MailProg=/bin/true
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost $hardware State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
: >"$dir/plugstack.conf"
export SLURM_CONF=$dir/slurm.conf

slurmctld -f "$SLURM_CONF" -i || fail "slurmctld did not start: $(tail -n 3 "$dir/log/slurmctld.log" 2>/dev/null)"
slurmd -f "$SLURM_CONF" -N localhost || fail "slurmd did not start: $(tail -n 3 "$dir/log/slurmd.log" 2>/dev/null)"
for i in $(seq 150); do
  [ "$(sinfo -h -o %t 2>/dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %t 2>/dev/null)" = idle ] || fail "the node did not become idle: $(sinfo -h 2>&1; tail -n 3 "$dir/log/slurmctld.log")"
# The first job after a fresh start waits a few seconds for the scheduler: a probe job hides it.
sbatch --quiet --wait --output=/dev/null --ntasks=1 --wrap=true ||
  fail "a probe job failed: $(tail -n 3 "$dir/log/slurmd.log")"
echo "private SLURM up in $dir ($cpus CPUs, ports $ctld_port $slurmd_port): export SLURM_CONF=$SLURM_CONF"
