#!/usr/bin/env bash
# A real single-node Slurm on this machine (slurmctld + slurmd, munge
# authentication), for the Slurm test (tests/cli/slurm_campaign_test.sh) and
# for trying an emitted job set before a cluster sees it. As root, on Debian
# bookworm; no cgroups: proctrack/linuxproc, task/none. docs/cluster.md.
#   scripts/slurm-local.sh          install (apt-get), configure, start; returns at once if running
#   scripts/slurm-local.sh --stop   stop slurmd, slurmctld and the munged this script started
#   scripts/slurm-local.sh --status print whether it runs (exit 0) or not (exit 1)
# Finishes or fails within BAGNOLD_SLURM_BUDGET seconds (default 120), saying
# what it did. Refuses to overwrite a slurm.conf it did not write.
set -euo pipefail

budget="${BAGNOLD_SLURM_BUDGET:-120}"
deadline=$((SECONDS + budget))
conf=/etc/slurm/slurm.conf
marker="# written by bagnold scripts/slurm-local.sh"
partition=debug
state_dir=/var/spool/slurmctld
spool_dir=/var/spool/slurmd
log_dir=/var/log/slurm
munge_pid=/run/munge/munged.pid

say() { echo "slurm-local: $*"; }
die() { echo "slurm-local: $*" >&2; exit 1; }
left() { echo $((deadline - SECONDS)); }

mode=start
for arg in "$@"; do
  case "$arg" in
    --stop) mode=stop ;;
    --status) mode=status ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "slurm-local: unknown argument '$arg' (valid: --stop, --status, --help)" >&2; exit 2 ;;
  esac
done

host="$(hostname -s)"

# Up means: the controller answers and this node takes jobs.
node_state() { timeout 10 sinfo -h -n "$host" -o %T 2>/dev/null | head -n 1; }
controller_up() { [[ "$(timeout 10 scontrol ping 2>/dev/null)" == *"is UP"* ]]; }
slurm_up() {
  command -v sinfo >/dev/null || return 1
  controller_up || return 1
  case "$(node_state)" in idle|mixed|allocated|completing) return 0 ;; *) return 1 ;; esac
}
munge_ok() { command -v munge >/dev/null && timeout 5 munge -n 2>/dev/null | timeout 5 unmunge >/dev/null 2>&1; }

if [[ "$mode" == status ]]; then
  if slurm_up; then say "running: node $host $(node_state), partition $partition"; exit 0; fi
  say "not running"; exit 1
fi

if [[ "$mode" == stop ]]; then
  [[ $(id -u) -eq 0 ]] || die "--stop needs root"
  if command -v scontrol >/dev/null && controller_up; then
    timeout 20 scontrol shutdown >/dev/null 2>&1 || true
    say "asked slurmctld and slurmd to shut down"
  fi
  # The daemons write their pid files; stop what is left by those pids only.
  for pidfile in /run/slurmd.pid /run/slurmctld.pid; do
    for _ in $(seq 1 50); do
      [[ -s "$pidfile" ]] && kill -0 "$(cat "$pidfile")" 2>/dev/null || break
      sleep 0.2
    done
    # The pid is read once: a daemon removes its pid file as it exits.
    pid=$(cat "$pidfile" 2>/dev/null || true)
    if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" && say "stopped $(basename "$pidfile" .pid) (pid $pid)"
    fi
  done
  pid=$(cat "$munge_pid" 2>/dev/null || true)
  if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
    kill "$pid" && say "stopped munged (pid $pid)"
  fi
  say "stopped"
  exit 0
fi

if slurm_up; then
  say "already running: node $host $(node_state), partition $partition ($(sinfo -V 2>/dev/null))"
  exit 0
fi
[[ $(id -u) -eq 0 ]] || die "Slurm is not running and starting it needs root (sudo $0)"

# 1. Packages (Debian bookworm: slurm-wlm = slurmctld + slurmd + client + plugins).
missing=()
for p in slurm-wlm munge; do
  [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]})); then
  command -v apt-get >/dev/null || die "apt-get not found: this script expects Debian bookworm"
  export DEBIAN_FRONTEND=noninteractive
  if ! grep -q 'Candidate: [0-9]' <<<"$(apt-cache policy slurm-wlm 2>/dev/null)"; then
    say "apt-get update (slurm-wlm not in the package lists)"
    timeout "$(left)" apt-get update -q >/dev/null || die "apt-get update failed or ran out of the ${budget} s budget"
  fi
  # The packages' scripts must not start daemons with Debian's default
  # configuration: they are started below with ours.
  policy_added=0
  if [[ ! -e /usr/sbin/policy-rc.d ]]; then
    printf '#!/bin/sh\nexit 101\n' > /usr/sbin/policy-rc.d; chmod +x /usr/sbin/policy-rc.d; policy_added=1
  fi
  say "installing ${missing[*]} (apt-get, no recommends)"
  rc=0
  timeout "$(left)" apt-get install -y -q --no-install-recommends "${missing[@]}" >/tmp/slurm-local-apt.log 2>&1 || rc=$?
  ((policy_added)) && rm -f /usr/sbin/policy-rc.d
  ((rc == 0)) || { tail -n 5 /tmp/slurm-local-apt.log >&2; die "apt-get install ${missing[*]} failed (exit $rc; log /tmp/slurm-local-apt.log)"; }
fi
for exe in slurmctld slurmd sbatch scontrol munged; do
  command -v "$exe" >/dev/null || die "$exe not found after installing slurm-wlm and munge"
done

# 2. Munge: a key, its directories, the daemon as user munge.
if [[ ! -s /etc/munge/munge.key ]]; then
  mungekey --create --keyfile=/etc/munge/munge.key >/dev/null 2>&1 \
    || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  say "created /etc/munge/munge.key"
fi
chown munge:munge /etc/munge/munge.key; chmod 0400 /etc/munge/munge.key
install -d -o munge -g munge -m 0700 /etc/munge /var/lib/munge /var/log/munge
install -d -o munge -g munge -m 0755 /run/munge
if ! munge_ok; then
  runuser -u munge -- /usr/sbin/munged || die "munged did not start (see /var/log/munge/munged.log)"
  for _ in $(seq 1 50); do munge_ok && break; sleep 0.2; done
  munge_ok || die "munged started but munge -n | unmunge fails (see /var/log/munge/munged.log)"
  say "started munged (pid $(cat "$munge_pid" 2>/dev/null || echo '?'))"
fi

# 3. slurm.conf: this host as the controller and the only node, its hardware
# as slurmd -C reports it (CPUs=2 here), one default partition.
node_line="$(slurmd -C 2>/dev/null | grep '^NodeName=' | head -n 1)"
[[ -n "$node_line" ]] || die "slurmd -C printed no NodeName line"
node_line="$(sed -E "s/^NodeName=[^ ]+/NodeName=$host/" <<<"$node_line")"
want="$(cat <<EOF
$marker: a single-node Slurm without cgroups.
ClusterName=bagnold-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=bf_interval=5
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
KillWait=10
MinJobAge=900
StateSaveLocation=$state_dir
SlurmdSpoolDir=$spool_dir
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=$log_dir/slurmctld.log
SlurmdLogFile=$log_dir/slurmd.log
$node_line State=UNKNOWN
PartitionName=$partition Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
)"
if [[ -e "$conf" ]] && ! grep -qF "$marker" "$conf"; then
  die "$conf exists and was not written by this script: not touching a real configuration"
fi
mkdir -p /etc/slurm "$state_dir" "$spool_dir" "$log_dir"
if [[ ! -e "$conf" ]] || [[ "$(cat "$conf")" != "$want" ]]; then
  printf '%s\n' "$want" > "$conf"
  say "wrote $conf ($node_line, partition $partition)"
fi

# 4. The daemons (each forks into the background and writes its pid file).
if ! controller_up; then
  slurmctld || die "slurmctld did not start (see $log_dir/slurmctld.log)"
  for _ in $(seq 1 100); do controller_up && break; ((SECONDS < deadline)) || break; sleep 0.3; done
  controller_up || die "slurmctld does not answer scontrol ping (see $log_dir/slurmctld.log)"
  say "started slurmctld (pid $(cat /run/slurmctld.pid))"
fi
if ! { [[ -s /run/slurmd.pid ]] && kill -0 "$(cat /run/slurmd.pid)" 2>/dev/null; }; then
  slurmd || die "slurmd did not start (see $log_dir/slurmd.log)"
  say "started slurmd (pid $(cat /run/slurmd.pid 2>/dev/null || echo '?'))"
fi
while ((SECONDS < deadline)); do
  state="$(node_state)"
  case "$state" in
    idle|mixed|allocated|completing) break ;;
    down*|drain*|drained*) scontrol update NodeName="$host" State=RESUME >/dev/null 2>&1 || true ;;
  esac
  sleep 1
done
slurm_up || die "node $host is '$(node_state)', not idle, after ${budget} s (see $log_dir/slurmd.log, scontrol show node $host)"
say "running: node $host $(node_state), partition $partition, $(sinfo -V) (took ${SECONDS} s)"
