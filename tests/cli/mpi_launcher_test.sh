#!/usr/bin/env bash
# bagnold chute --np N starts LAMMPS under the launcher BAGNOLD_MPIRUN names
# ({np} -> N, split on whitespace, each word reaching the launcher as it was
# written); unset, under `mpirun -np N [--allow-run-as-root] --oversubscribe`
# as always; a value without {np} is refused (exit 2) naming the variable;
# one rank runs without a launcher. Stubs record their arguments: nothing
# real is run.
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin"
# A launcher or engine stub: its arguments, one per line, then exit 1 (the run fails).
stub() { printf '#!/bin/sh\nfor a in "$@"; do printf "%%s\\n" "$a"; done > %s\nexit 1\n' "$2" > "$1"; chmod +x "$1"; }
stub "$work/bin/mpirun" "$work/mpirun.args"
stub "$work/launch" "$work/launch.args"
stub "$work/lmp" "$work/lmp.args"
# The failed runs keep their run folder: inside $work, removed with it.
chute=(chute --preset quick --theta 24 --kn 2e5 --t-equil 0 --t-sample 12 --lmp "$work/lmp" --workdir "$work/run")
fail() { echo "FAIL: $*"; exit 1; }

# Unset: the default launcher, found on PATH.
rc=0; env -u BAGNOLD_MPIRUN PATH="$work/bin:$PATH" "$bagnold" "${chute[@]}" --np 2 >"$work/out" 2>&1 || rc=$?
((rc != 0)) || fail "a run whose launcher exits 1 succeeded"
expected=(-np 2)
[[ $(id -u) -eq 0 ]] && expected+=(--allow-run-as-root)
expected+=(--oversubscribe "$work/lmp" -in)
mapfile -t got < <(head -n ${#expected[@]} "$work/mpirun.args")
[[ "${got[*]}" == "${expected[*]}" ]] || fail "default launcher got '${got[*]}', expected '${expected[*]}'"

# Set: every {np} replaced, words with shell characters passed unchanged.
BAGNOLD_MPIRUN="$work/launch -n {np} --tag=x;y \$HOME -c{np}" "$bagnold" "${chute[@]}" --np 3 >"$work/out" 2>&1 || true
mapfile -t got < <(head -n 6 "$work/launch.args")
expected=(-n 3 "--tag=x;y" '$HOME' -c3 "$work/lmp")
[[ "${got[*]}" == "${expected[*]}" ]] || fail "BAGNOLD_MPIRUN launcher got '${got[*]}', expected '${expected[*]}'"
[[ ! -e "$work/lmp.args" ]] || fail "the engine ran outside the launcher"

# Without {np}: refused before anything runs, naming the variable.
rm -f "$work/launch.args"
rc=0; BAGNOLD_MPIRUN="srun" "$bagnold" "${chute[@]}" --np 2 >"$work/out" 2>&1 || rc=$?
((rc == 2)) || fail "BAGNOLD_MPIRUN=srun: exit $rc, expected 2"
grep -q "BAGNOLD_MPIRUN = 'srun': expected an MPI launcher with {np}" "$work/out" || fail "no message: $(cat "$work/out")"
BAGNOLD_MPIRUN="" "$bagnold" "${chute[@]}" --np 2 >"$work/out" 2>&1 && fail "empty BAGNOLD_MPIRUN accepted"
grep -q "BAGNOLD_MPIRUN = ''" "$work/out" || fail "empty BAGNOLD_MPIRUN: $(cat "$work/out")"

# One rank: no launcher, whatever the variable says.
BAGNOLD_MPIRUN="$work/launch -n {np}" "$bagnold" "${chute[@]}" --np 1 >"$work/out" 2>&1 || true
[[ ! -e "$work/launch.args" ]] || fail "one rank went through the launcher"
[[ "$(head -n 1 "$work/lmp.args")" == "-in" ]] || fail "one rank did not run the engine directly"
echo "MPI launcher: default unchanged, BAGNOLD_MPIRUN honoured and quoted, {np} required"
