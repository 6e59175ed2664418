#!/usr/bin/env bash
# A campaign stopped leaves no run behind, and a run another process holds is
# never started twice:
#   A. SIGTERM to the campaign (as `kill` or a scheduler sends it): it stops
#      both running runs and ends with 128 + 15; nothing of the folder runs on;
#      a re-run completes both.
#   B. kill -9 of the campaign alone (its runs are in their own process groups):
#      the runs end too (they are told by SIGTERM when their parent dies).
#   C. a run whose work/<id>.lock another process holds is not started: the
#      campaign says so and exits 1, and runs it once the lock is free.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
trap 'pkill -f -- "$work" 2>/dev/null || true; rm -rf "$work"' EXIT
{ name_toml signal-test; ed_toml 15000; } > "$work/p.toml"
runs_alive() { pgrep -f -- "ed .*$1" >/dev/null; }
wait_for_runs() {  # until both runs have started (their logs exist), up to 120 s
  for _ in $(seq 1 1200); do
    [[ -f "$1/logs/ed_phi0.300_n256.log" && -f "$1/logs/ed_phi0.350_n256.log" ]] && runs_alive "$1" && return 0
    sleep 0.1
  done
  echo "the runs did not start"; exit 1
}
wait_gone() {  # until no process of the folder is left, up to 10 s
  for _ in $(seq 1 100); do runs_alive "$1" || return 0; sleep 0.1; done
  echo "a run of $1 outlived its campaign:"; pgrep -af -- "$1"; exit 1
}

# A.
out="$work/a"
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/a.log" 2>&1 &
campaign=$!
wait_for_runs "$out"
kill -TERM "$campaign"
status=0; wait "$campaign" || status=$?
[[ "$status" == 143 ]] || { echo "A: exit $status, expected 143"; cat "$work/a.log"; exit 1; }
grep -q "stopping 2 running runs" "$work/a.log" || { echo "A: no stop message"; cat "$work/a.log"; exit 1; }
wait_gone "$out"
[[ ! -f "$out/ed_phi0.300_n256.h5" && ! -f "$out/ed_phi0.350_n256.h5" ]] || { echo "A: a run finished: not testing"; exit 1; }
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/a2.log" 2>&1 || { cat "$work/a2.log"; exit 1; }
grep -q "2 runs: 2 complete or skipped, 0 failed" "$work/a2.log" || { echo "A: re-run"; cat "$work/a2.log"; exit 1; }

# B.
out="$work/b"
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/b.log" 2>&1 &
campaign=$!
wait_for_runs "$out"
kill -9 "$campaign"
wait "$campaign" 2>/dev/null || true
wait_gone "$out"

# C.
out="$work/c"
mkdir -p "$out/work"
flock "$out/work/ed_phi0.300_n256.lock" sleep 600 &
holder=$!
sleep 0.5
status=0; "$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/c.log" 2>&1 || status=$?
[[ "$status" == 1 ]] || { echo "C: exit $status, expected 1"; cat "$work/c.log"; exit 1; }
grep -q "not started ed_phi0.300_n256: being run by another process" "$work/c.log" || { echo "C: message"; cat "$work/c.log"; exit 1; }
[[ -f "$out/ed_phi0.350_n256.h5" && ! -f "$out/ed_phi0.300_n256.h5" ]] || { echo "C: wrong runs ran"; ls "$out"; exit 1; }
pkill -P "$holder" 2>/dev/null || true; wait "$holder" 2>/dev/null || true
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 2 >"$work/c2.log" 2>&1 || { cat "$work/c2.log"; exit 1; }
grep -q "2 runs (1 complete, skipped)" "$work/c2.log" || { echo "C: re-run"; cat "$work/c2.log"; exit 1; }
echo "campaign stops its runs and never starts one twice"
