#!/usr/bin/env bash
# A small campaign (three short ED runs, a two-stage LAMMPS ladder in the quick
# geometry, and the report) SIGKILLed at random moments, resumed after each,
# loses nothing and does nothing twice:
#   - the final summary.csv is bitwise the one of an uninterrupted run;
#   - no run is started again once its result has landed (its result file,
#     once there, keeps its inode and bytes to the end), and a run is started
#     again only after an attempt that was killed while it ran (its result had
#     not landed); no campaign prints a run's outcome twice;
#   - no temporary, no set-aside checkpoint, no run refused as "being run by
#     another process", no lock still held and no process left.
# Each kill is either of the whole session (every process: as a machine or a
# batch system kills) or of the campaign alone (its runs are then told by
# SIGTERM on their parent's death and hold their locks until they end); the
# next attempt starts once every process of the killed one has ended.
# The moments are seeded: BAGNOLD_KILL_SEED (default 28), BAGNOLD_KILLS
# (default 20). Attempt k is killed after u_k * D, u_k uniform in (0, 1) and
# D the length of the last attempt that ran to its end (first: the
# uninterrupted reference), so the kills fall over the whole campaign,
# the report included, as less and less is left to do.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
seed="${BAGNOLD_KILL_SEED:-28}"
kills="${BAGNOLD_KILLS:-20}"
work="$(mktemp -d)"
sessions=()
cleanup() {
  for s in "${sessions[@]}"; do
    for group in $(ps -o pgid= -s "$s" 2>/dev/null | sort -u); do kill -9 -- -"$group" 2>/dev/null || true; done
  done
  [[ -n "${BAGNOLD_KILL_KEEP:-}" ]] && { echo "kept $work"; return; }
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $1"; [[ -n "${2:-}" && -f "$2" ]] && tail -n 40 "$2"; exit 1; }
t0=$(date +%s.%N)
now() { /usr/bin/python3 -c "import time; print(f'{time.time() - $t0:.2f}')"; }

{ name_toml kill-test
  printf '[ed]\nphi = [0.30, 0.35, 0.40]\nn = [256]\nequilibrate = 200\naverage = 12000\nseed = 3\n'
  ladder_toml "2e5, 2e6" "dt_fraction = [50, 20]" "t_equil_first = 0.5" "t_equil = 0.5" "t_sample = 12" \
    "t_sample_first = 12"; } > "$work/p.toml"
campaign=("$bagnold" campaign --preset "$work/p.toml" --jobs 2 --report)

# The reference: the same campaign, never interrupted.
start=$(date +%s.%N)
"${campaign[@]}" --out "$work/ref" >"$work/ref.log" 2>&1 || fail "uninterrupted campaign failed" "$work/ref.log"
reference_seconds=$(/usr/bin/python3 -c "import time; print(f'{time.time() - $start:.2f}')")
[[ -s "$work/ref/summary.csv" ]] || fail "reference wrote no summary.csv" "$work/ref.log"
mapfile -t ids < <("${campaign[@]}" --out "$work/ref" --list | awk '{print $1}')
[[ ${#ids[@]} -eq 5 ]] || fail "expected 5 runs, got ${#ids[@]}: ${ids[*]}"
echo "seed $seed, $kills kills; uninterrupted campaign: ${reference_seconds} s, runs: ${ids[*]}"

# The kill moments: u_k and whether the whole session (1) or the campaign alone (0) is killed.
mapfile -t plan < <(/usr/bin/python3 -c "
import random
r = random.Random($seed)
for _ in range(4 * $kills): print(f'{r.random():.4f} {r.randrange(2)}')")

out="$work/out"
declare -A first_seen started_in
killed_attempts=" "
landed=0
attempt=0
D="$reference_seconds"
snapshot() {  # after attempt $1: every result file's inode and hash, none rewritten
  local a="$1" id f now_id
  for id in "${ids[@]}"; do
    f="$out/$id.h5"
    [[ -f "$f" ]] || continue
    now_id="$(stat -c %i "$f") $(sha256sum "$f" | cut -d' ' -f1)"
    if [[ -z "${first_seen[$id]:-}" ]]; then
      first_seen[$id]="$a $now_id"
    elif [[ "${first_seen[$id]#* }" != "$now_id" ]]; then
      fail "$id: its result, there since attempt ${first_seen[$id]%% *}, was rewritten by attempt $a"
    fi
  done
}
wait_session_gone() {  # every process of session $1 ended, up to 20 s
  for _ in $(seq 1 200); do pgrep -s "$1" >/dev/null || return 0; sleep 0.1; done
  ps -o pid,pgid,stat,cmd -s "$1"; fail "processes of killed attempt $attempt outlived it by 20 s"
}
while [[ $landed -lt $kills ]]; do
  [[ $attempt -lt ${#plan[@]} ]] || fail "$landed of $kills kills landed in $attempt attempts"
  read -r u whole <<<"${plan[$attempt]}"
  attempt=$((attempt + 1))
  delay=$(/usr/bin/python3 -c "print(f'{$u * $D:.2f}')")
  log="$work/attempt$attempt.log"
  a_start=$(date +%s.%N)
  setsid "${campaign[@]}" --out "$out" >"$log" 2>&1 &
  leader=$!
  sessions+=("$leader")
  # Sleeps until the moment or until the campaign ends, whichever is first.
  /usr/bin/python3 -c "
import os, time, sys
end = time.time() + $delay
while time.time() < end:
    try: os.kill($leader, 0)
    except OSError: sys.exit(0)
    if open('/proc/$leader/stat').read().split(')')[1].split()[0] == 'Z': sys.exit(0)
    time.sleep(0.01)"
  if kill -0 "$leader" 2>/dev/null && [[ "$(ps -o stat= -p "$leader" | cut -c1)" != Z ]]; then
    what="campaign alone"
    if [[ $whole == 1 ]]; then
      what="whole session"
      for group in $(ps -o pgid= -s "$leader" | sort -u); do kill -9 -- -"$group" 2>/dev/null || true; done
    else
      kill -9 "$leader"
    fi
    wait "$leader" 2>/dev/null || true
    wait_session_gone "$leader"
    landed=$((landed + 1))
    killed_attempts+="$attempt "
    echo "kill $landed/$kills: attempt $attempt after ${delay} s (u = $u of D = $D s): SIGKILL to the $what; $(grep -c ': started' "$log" || true) run(s) started in it"
  else
    rc=0; wait "$leader" || rc=$?
    D=$(/usr/bin/python3 -c "import time; print(f'{max(0.5, time.time() - $a_start):.2f}')")
    [[ $rc -eq 0 ]] || fail "attempt $attempt ended by itself with exit $rc" "$log"
    echo "attempt $attempt ended by itself (exit 0) before its moment (${delay} s): D = $D s from now on"
  fi
  for id in "${ids[@]}"; do
    n=$(grep -c -- "  $id: started" "$log" || true)
    [[ $n -le 1 ]] || fail "attempt $attempt started $id $n times" "$log"
    [[ $n -eq 1 ]] && started_in[$id]+="$attempt "
  done
  ! grep -q "being run by another process" "$log" || fail "attempt $attempt found a run's lock still held" "$log"
  snapshot "$attempt"
done

# The last attempt, uninterrupted.
attempt=$((attempt + 1))
log="$work/attempt$attempt.log"
"${campaign[@]}" --out "$out" >"$log" 2>&1 || fail "the final resume failed" "$log"
for id in "${ids[@]}"; do
  n=$(grep -c -- "  $id: started" "$log" || true)
  [[ $n -eq 1 ]] && started_in[$id]+="$attempt "
done
snapshot "$attempt"

cmp "$work/ref/summary.csv" "$out/summary.csv" || {
  diff "$work/ref/summary.csv" "$out/summary.csv" | head -20; fail "summary.csv differs from the uninterrupted run's"; }
for id in "${ids[@]}"; do
  [[ -n "${first_seen[$id]:-}" ]] || fail "$id has no result"
  landed_in="${first_seen[$id]%% *}"
  for a in ${started_in[$id]:-}; do
    [[ $a -le $landed_in ]] || fail "$id was started in attempt $a after its result landed in attempt $landed_in"
    if [[ $a -lt $landed_in && "$killed_attempts" != *" $a "* ]]; then
      fail "$id was started in attempt $a, which was not killed, yet its result landed only in attempt $landed_in"
    fi
  done
  # The outcome line "[k/n] id: status" of every attempt: at most one in all.
  n_done=$(cat "$work"/attempt*.log | grep -c -- "] $id: " || true)
  [[ $n_done -le 1 ]] || fail "$id was reported finished $n_done times"
  echo "  $id: started in attempts ${started_in[$id]:-(none: landed in a killed attempt's last moment)}; result since attempt $landed_in"
done
leftovers=$(find "$out" \( -name '*.tmp*' -o -name '*.failed' -o -name '*.other-parameters' \) | head)
[[ -z "$leftovers" ]] || fail "left behind: $leftovers"
for lock in "$out"/work/*.lock; do
  flock -n "$lock" true || fail "$lock is still held"
done
for s in "${sessions[@]}"; do ! pgrep -s "$s" >/dev/null || fail "a process of session $s is still alive"; done
echo "$landed kills in $attempt attempts (seed $seed): summary.csv identical to the uninterrupted run's, no run done twice; $(now) s in all"
