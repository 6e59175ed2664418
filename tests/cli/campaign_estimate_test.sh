#!/usr/bin/env bash
# How long a campaign will take, as the command line says it: --list gives
# every run an estimated CPU time (positive, in a readable unit) and a state,
# and the whole campaign's estimate; a campaign's first line gives the
# estimate, each "done" line k/n, the core-hours done of those to run and the
# time left, the last one "nothing left". A tiny ED preset, two runs.
set -euo pipefail
bagnold="$1"
source "$(dirname "$0")/lib.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "$1"; [[ -n "${2:-}" ]] && cat "$2"; exit 1; }
cost='[0-9]+(\.[0-9])? core-(s|min|h)'
wall='[0-9]+(\.[0-9])? (s|min|h)'

# The quick preset: one line per run, its cost column positive.
"$bagnold" validate --list --out "$work/none" >"$work/quick.txt" 2>"$work/quick.err"
n=$(wc -l <"$work/quick.txt")
[[ "$n" -ge 10 ]] || fail "validate --list printed $n runs" "$work/quick.txt"
while read -r id kind ranks value unit state; do
  [[ "$unit" =~ ^core-(s|min|h)$ ]] || fail "$id: no cost column ('$value $unit')" "$work/quick.txt"
  awk -v v="$value" 'BEGIN { exit !(v > 0) }' || fail "$id: cost $value $unit is not positive" "$work/quick.txt"
  [[ "$state" == pending ]] || fail "$id: state '$state' in an empty folder" "$work/quick.txt"
done <"$work/quick.txt"
grep -Eq "^validate 'quick' into $work/none: $n runs \(0 complete, skipped\), about $cost to run, estimated $wall on [0-9]+ jobs?$" \
  "$work/quick.err" || fail "no estimate of the whole campaign" "$work/quick.err"
[[ ! -e "$work/none" ]] || fail "--list created the results folder"

{ name_toml estimate-test; ed_toml 2000; } >"$work/p.toml"
out="$work/res"
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --jobs 1 >"$work/run.out" 2>"$work/run.log" \
  || fail "the campaign failed" "$work/run.log"
head -1 "$work/run.log" | grep -Eq "^campaign 'estimate-test' into $out: 2 runs \(0 complete, skipped\), about $cost to run, estimated $wall on 1 job, 1 MPI rank per chute$" \
  || fail "first line is not the estimate" "$work/run.log"
grep -Eq "^\[1/2\] ed_phi0\.3[05]0_n256: [a-z]+ \([0-9]+ s; $cost of $cost done, about $wall left\)$" "$work/run.log" \
  || fail "no first done line with progress" "$work/run.log"
grep -Eq "^\[2/2\] ed_phi0\.3[05]0_n256: [a-z]+ \([0-9]+ s; ($cost) of \1 done, nothing left\)$" "$work/run.log" \
  || fail "no last done line" "$work/run.log"
[[ $(grep -c '^\[' "$work/run.log") == 2 ]] || fail "not one line per run" "$work/run.log"

# Complete now: --list says so, and nothing is left to run.
"$bagnold" campaign --preset "$work/p.toml" --out "$out" --list >"$work/list.txt" 2>"$work/list.err"
[[ $(grep -c ' complete$' "$work/list.txt") == 2 ]] || fail "runs not listed complete" "$work/list.txt"
grep -Eq ": 2 runs \(2 complete, skipped\), about 0 core-s to run, estimated 0 s on " "$work/list.err" \
  || fail "complete runs still cost something" "$work/list.err"
echo "ok"
