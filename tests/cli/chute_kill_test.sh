#!/usr/bin/env bash
# A chute killed mid-run (kill -9 of bagnold and its LAMMPS child) leaves no
# result that looks complete, and running it again redoes it:
#   A. `bagnold chute --out X.h5` killed while LAMMPS runs: no X.h5 and no
#      temporary beside it; the same command again writes a whole X.h5 (the
#      partial chute.json the killed engine left in --workdir is not reported).
#   B. the same run as a campaign run, killed the same way: no <id>.h5; the
#      campaign run again starts it (never "already complete") and ends with
#      a complete result the report reads.
#   C. `bagnold chute` that is not the leader of its process group (started
#      by a shell script), sent SIGTERM alone: it stops its LAMMPS, exits
#      128 + 15 naming the signal, and leaves no result and no temporary
#      folder; sent SIGKILL alone, its LAMMPS ends too (no orphan engine).
# A tiny chute (quick geometry, 0.5 + 12 tau) so each run takes seconds.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
cleanup() {
  if [[ ${leader:-0} -gt 0 ]]; then
    for group in $(ps -o pgid= -s "$leader" | sort -u); do kill -9 -- -"$group" 2>/dev/null || true; done
  fi
  rm -rf "$work"
}
trap cleanup EXIT
short=(--theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 12)

# Waits until the LAMMPS child in session $1 (started by setsid) has written
# thermo output (it is mid-run); sets engine_pid, engine_dir (its working
# folder) and chute_pid (the bagnold that started it).
engine_mid_run() {
  local session="$1"
  engine_pid=""
  engine_dir=""
  for _ in $(seq 1 1200); do  # up to 120 s on a loaded machine
    engine_pid="$(pgrep -s "$session" -x bagnold-lmp | head -1 || true)"
    if [[ -n "$engine_pid" ]]; then
      engine_dir="$(readlink "/proc/$engine_pid/cwd" || true)"
      [[ -n "$engine_dir" ]] && grep -q '^ *Step' "$engine_dir/log.lammps" 2>/dev/null && break
    fi
    kill -0 "$session" 2>/dev/null || { echo "run ended before the signal: test is not testing"; exit 1; }
    sleep 0.1
  done
  [[ -n "$engine_pid" ]] || { echo "no LAMMPS child in session $session"; exit 1; }
  chute_pid="$(pgrep -s "$session" -x bagnold | head -1 || true)"
}

# The engine of session $1 mid-run, then every process group of the session
# killed with -9 (a campaign runs each run in a group of its own).
kill_mid_run() {
  local session="$1"
  engine_mid_run "$session"
  for group in $(ps -o pgid= -s "$session" | sort -u); do kill -9 -- -"$group" 2>/dev/null || true; done
  wait "$session" 2>/dev/null || true
  for _ in $(seq 1 50); do pgrep -s "$session" >/dev/null || break; sleep 0.1; done
  ! pgrep -s "$session" >/dev/null || { echo "processes of session $session survived kill -9"; ps -o pid,pgid,cmd -s "$session"; exit 1; }
}

# ----- A: bagnold chute -----
mkdir -p "$work/a"
setsid "$bagnold" chute "${short[@]}" --workdir "$work/a/run" --out "$work/a/x.h5" --format json \
  >"$work/a/first.json" 2>"$work/a/first.err" &
leader=$!
kill_mid_run "$leader"
[[ ! -e "$work/a/x.h5" ]] || { echo "A: a killed chute left a result file"; exit 1; }
if ls "$work/a" | grep -q 'tmp'; then echo "A: a killed chute left a temporary result"; ls -la "$work/a"; exit 1; fi
"$bagnold" chute "${short[@]}" --workdir "$work/a/run" --out "$work/a/x.h5" --format json \
  >"$work/a/second.json" 2>"$work/a/second.err" || { echo "A: re-run failed"; cat "$work/a/second.err"; exit 1; }
grep -q '"status"' "$work/a/second.json" || { echo "A: re-run printed no summary"; cat "$work/a/second.json"; exit 1; }
mkdir -p "$work/a/report" && cp "$work/a/x.h5" "$work/a/report/"
"$bagnold" report --no-figures "$work/a/report" >"$work/a/report.log" 2>&1 ||
  { echo "A: the re-run's result is not a whole result file"; cat "$work/a/report.log"; exit 1; }
grep -q 'report: 0 ED runs, 1 chute runs' "$work/a/report.log" || { cat "$work/a/report.log"; exit 1; }

# ----- B: the same chute as a campaign run -----
# A ladder's first stage takes t_equil_first/t_sample_first: the tiny chute.
{ name_toml chute-kill-test; ladder_toml "2e5, 2e6" "t_equil_first = 0.5" "t_sample_first = 12"; } > "$work/p.toml"
id=chute_lammps_theta24_kn2e5
out="$work/b"
setsid "$bagnold" campaign --preset "$work/p.toml" --out "$out" --run "$id" --jobs 1 >"$work/b-first.log" 2>&1 &
leader=$!
kill_mid_run "$leader"
# The killed run's temporary engine folder (bagnold chute removes it only when it ends).
case "$engine_dir" in */bagnold-chute-*) rm -rf "$engine_dir" ;; esac
[[ ! -e "$out/$id.h5" ]] || { echo "B: a killed campaign chute left its result file"; exit 1; }
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --run "$id" --jobs 1 >"$work/b-second.log" 2>&1 ||
  { echo "B: campaign re-run failed"; cat "$work/b-second.log"; exit 1; }
grep -Eq "\([1-9][0-9]* complete, skipped\)" "$work/b-second.log" && { echo "B: the killed run was taken as complete"; cat "$work/b-second.log"; exit 1; }
grep -q "$id: started" "$work/b-second.log" || { echo "B: the killed run was not started again"; cat "$work/b-second.log"; exit 1; }
[[ -f "$out/$id.h5" ]] || { echo "B: no result after the re-run"; cat "$work/b-second.log"; exit 1; }
mkdir -p "$work/b-report" && cp "$out/$id.h5" "$work/b-report/"
"$bagnold" report --no-figures "$work/b-report" >"$work/b-report.log" 2>&1 ||
  { echo "B: the re-run's result is not a whole result file"; cat "$work/b-report.log"; exit 1; }
if find "$out" -maxdepth 1 -name '*tmp*' | grep -q .; then echo "B: temporary result left"; ls -la "$out"; exit 1; fi

# ----- C: a signal to bagnold alone, not to its group -----
# bagnold chute must not lead its group here: the signal goes to it alone.
not_leader() {
  [[ -n "$chute_pid" ]] || { echo "C: no bagnold chute in the session"; exit 1; }
  [[ "$(ps -o pgid= -p "$chute_pid" | tr -d ' ')" != "$chute_pid" ]] || { echo "C: bagnold leads its group"; exit 1; }
}
gone_within() {  # pid, seconds
  for _ in $(seq 1 $(( $2 * 10 ))); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  return 1
}
mkdir -p "$work/c"
export TMPDIR="$work/c/tmp" && mkdir -p "$TMPDIR"
# Starts `bagnold chute --out $work/c/$1.h5` from a script (bagnold is then
# not its group's leader), its stderr in $1.err and exit status in $1.rc,
# and waits for its engine to be mid-run.
start_from_script() {
  # (mktemp paths and the arguments hold no spaces or quotes)
  setsid bash -c "'$bagnold' chute ${short[*]} --out '$work/c/$1.h5' >/dev/null 2>'$work/c/$1.err'; echo \$? >'$work/c/$1.rc'" &
  leader=$!
  engine_mid_run "$leader"
  not_leader
}
start_from_script x
kill -TERM "$chute_pid"
gone_within "$engine_pid" 5 || { echo "C: LAMMPS outlived SIGTERM to bagnold chute"; exit 1; }
wait "$leader" || true
[[ "$(cat "$work/c/x.rc")" == 143 ]] || { echo "C: exit $(cat "$work/c/x.rc"), expected 143"; cat "$work/c/x.err"; exit 1; }
grep -q 'stopped by Terminated' "$work/c/x.err" || { echo "C: no 'stopped by'"; cat "$work/c/x.err"; exit 1; }
[[ ! -e "$work/c/x.h5" ]] || { echo "C: a stopped chute left a result file"; exit 1; }
# (OpenMPI's own session folder, ompi.*, is MPI's to remove)
! ls "$TMPDIR" | grep -q bagnold-chute || { echo "C: a stopped chute left its temporary folder"; ls -la "$TMPDIR"; exit 1; }
start_from_script y
kill -KILL "$chute_pid"
gone_within "$engine_pid" 5 || { echo "C: LAMMPS outlived kill -9 of bagnold chute (orphan engine)"; exit 1; }
wait "$leader" || true
[[ ! -e "$work/c/y.h5" ]] || { echo "C: a killed chute left a result file"; exit 1; }
unset TMPDIR
leader=0
echo "killed chutes are run again, never reported from a partial file; a stopped chute stops its engine"
