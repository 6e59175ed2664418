#!/usr/bin/env bash
# A small campaign (three short ED runs, a two-stage LAMMPS ladder in the quick
# geometry, and the report) SIGKILLed at random moments, resumed after each,
# loses nothing and does nothing twice; in every round:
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
# (default 20). Attempt k is killed after u_k * D_k, u_k uniform in (0, 1)
# and D_k what an uninterrupted resume would take by the uninterrupted run's
# times (the runs without a result: the chute stages one after another on one
# of the two job slots, the ED runs beside them; then the report), so the
# kills fall over the whole campaign, the report included, as less and less
# is left to do. A chute killed mid-run starts again, so a stage completes
# only in an attempt that lasts longer than it. Once every run has its
# result, one attempt (the report alone) is killed or let end, the round is
# resumed to its end and checked, and a new round starts in a fresh folder
# until every kill has landed: most kills fall while runs are going.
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
  printf '[ed]\nphi = [0.30, 0.35, 0.40]\nn = [256]\nequilibrate = 200\naverage = 4000\nseed = 3\n'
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
# The campaign once everything is done: the report alone.
start=$(date +%s.%N)
"${campaign[@]}" --out "$work/ref" >"$work/ref-again.log" 2>&1 || fail "complete campaign failed" "$work/ref-again.log"
report_seconds=$(/usr/bin/python3 -c "import time; print(f'{time.time() - $start:.2f}')")
declare -A ref_seconds
for id in "${ids[@]}"; do
  ref_seconds[$id]=$(sed -n "s/^\[[0-9]*\/[0-9]*\] $id: .*(\([0-9.]*\) s[;)].*$/\1/p" "$work/ref.log")
  [[ -n "${ref_seconds[$id]}" ]] || fail "no time of $id in the uninterrupted run" "$work/ref.log"
done
echo "seed $seed, $kills kills; uninterrupted campaign: ${reference_seconds} s (the report alone: ${report_seconds} s)"
for id in "${ids[@]}"; do echo "  $id: ${ref_seconds[$id]} s"; done
# D: an uninterrupted resume's length by these times.
remaining() {
  local chain=0 ed=0 id
  for id in "${ids[@]}"; do
    [[ -f "$out/$id.h5" ]] && continue
    if [[ $id == chute_* ]]; then chain="$chain + ${ref_seconds[$id]}"; else ed="$ed + ${ref_seconds[$id]}"; fi
  done
  /usr/bin/python3 -c "c = $chain; e = $ed; print(f'{max(c, (c + e) / 2) + $report_seconds:.2f}')"
}

# The kill moments: u_k and whether the whole session (1) or the campaign alone (0) is killed.
mapfile -t plan < <(/usr/bin/python3 -c "
import random
r = random.Random($seed)
for _ in range(4 * $kills): print(f'{r.random():.4f} {r.randrange(2)}')")

declare -A first_seen started_in
landed=0
drawn=0
round=0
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
record_starts() {  # the runs attempt $1 (log $2) started: each at most once
  local id n
  for id in "${ids[@]}"; do
    n=$(grep -c -- "  $id: started" "$2" || true)
    [[ $n -le 1 ]] || fail "attempt $1 started $id $n times" "$2"
    [[ $n -eq 1 ]] && started_in[$id]+="$1 "
  done
  ! grep -q "being run by another process" "$2" || fail "attempt $1 found a run's lock still held" "$2"
}

# Rounds: a fresh folder, killed and resumed until every run has its result
# and one more attempt (the report alone) has been killed or has ended; then
# resumed once more uninterrupted and checked. Rounds go on until every kill
# has landed, so that most kills fall while runs are going.
while [[ $landed -lt $kills ]]; do
  round=$((round + 1))
  out="$work/round$round"
  first_seen=()
  started_in=()
  killed_attempts=" "
  attempt=0
  report_only=0
  echo "round $round:"
  while [[ $landed -lt $kills && $report_only -eq 0 ]]; do
    [[ $drawn -lt ${#plan[@]} ]] || fail "$landed of $kills kills landed in $drawn attempts"
    read -r u whole <<<"${plan[$drawn]}"
    drawn=$((drawn + 1))
    attempt=$((attempt + 1))
    D=$(remaining)
    [[ "$D" == "$(/usr/bin/python3 -c "print(f'{$report_seconds:.2f}')")" ]] && report_only=1
    delay=$(/usr/bin/python3 -c "print(f'{$u * $D:.2f}')")
    log="$out-attempt$attempt.log"
    a_start=$(date +%s.%N)
    setsid "${campaign[@]}" --out "$out" >"$log" 2>&1 &
    leader=$!
    sessions+=("$leader")
    # Sleeps until the moment or until the campaign ends, whichever is first.
    /usr/bin/python3 -c "
import os, time, sys
end = time.time() + $delay
while time.time() < end:
    try:
        if open('/proc/$leader/stat').read().split(')')[1].split()[0] == 'Z': sys.exit(0)
    except OSError: sys.exit(0)
    time.sleep(0.01)"
    what="campaign alone"
    if [[ $whole == 1 ]]; then
      what="whole session"
      for group in $(ps -o pgid= -s "$leader" | sort -u); do kill -9 -- -"$group" 2>/dev/null || true; done
    else
      kill -9 "$leader" 2>/dev/null || true
    fi
    rc=0; wait "$leader" 2>/dev/null || rc=$?
    wait_session_gone "$leader"
    if [[ $rc -eq 137 ]]; then
      landed=$((landed + 1))
      killed_attempts+="$attempt "
      echo "  kill $landed/$kills: attempt $attempt after ${delay} s (u = $u of D = $D s): SIGKILL to the $what; $(grep -c ': started' "$log" || true) run(s) started in it"
    else
      took=$(/usr/bin/python3 -c "import time; print(f'{time.time() - $a_start:.2f}')")
      [[ $rc -eq 0 ]] || fail "attempt $attempt ended by itself with exit $rc" "$log"
      echo "  attempt $attempt ended by itself (exit 0) in $took s, before its moment (${delay} s of D = $D s)"
    fi
    record_starts "$attempt" "$log"
    snapshot "$attempt"
  done

  # The last attempt, uninterrupted.
  attempt=$((attempt + 1))
  log="$out-attempt$attempt.log"
  "${campaign[@]}" --out "$out" >"$log" 2>&1 || fail "the final resume failed" "$log"
  record_starts "$attempt" "$log"
  snapshot "$attempt"

  cmp "$work/ref/summary.csv" "$out/summary.csv" || {
    diff "$work/ref/summary.csv" "$out/summary.csv" | head -20; fail "round $round: summary.csv differs from the uninterrupted run's"; }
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
    n_done=$(cat "$out"-attempt*.log | grep -c -- "] $id: " || true)
    [[ $n_done -le 1 ]] || fail "$id was reported finished $n_done times"
    echo "    $id: started in attempts ${started_in[$id]:-(none: it landed as an attempt was killed)}; result since attempt $landed_in"
  done
  leftovers=$(find "$out" \( -name '*.tmp*' -o -name '*.failed' -o -name '*.other-parameters' \) | head)
  [[ -z "$leftovers" ]] || fail "left behind: $leftovers"
  for lock in "$out"/work/*.lock; do
    flock -n "$lock" true || fail "$lock is still held"
  done
  for s in "${sessions[@]}"; do ! pgrep -s "$s" >/dev/null || fail "a process of session $s is still alive"; done
  echo "  round $round: summary.csv identical to the uninterrupted run's, no run done twice, nothing left behind"
done
echo "$landed kills in $drawn attempts over $round rounds (seed $seed): all rounds as the uninterrupted run; $(now) s in all"
