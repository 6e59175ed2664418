#!/usr/bin/env bash
# The hostile probe: a few hundred nonsense invocations of `bagnold` (every
# subcommand: bad numbers nan, inf, -1, 1e308, empty, huge integers, words,
# unwritable paths, missing and foreign files), plus valid controls at the
# edges of the ranges. Flags
#   accepted   nonsense that exited 0 (or, for a chute, reached its engine)
#   exit       an exit status other than 0, 2 (refused) or 1 (a run that failed)
#   nan/inf    'nan' or 'inf' in the stdout/JSON or the HDF5 summary of a run that was accepted
#   raw        raw C++/library text in the output (std::, basic_, filesystem error, HDF5 error, terminate)
#   late       a refusal that came only after work (> 3 s), or that left files behind
#
#   scripts/probe/hostile.sh [BAGNOLD] [OUT]      (default: build/apps/bagnold, /tmp/bagnold-probe)
#
# Cheap: runs are tiny (ED N = 256, a few collisions per particle), chutes get
# a stub engine (--lmp /bin/true, BAGNOLD_LMP=/bin/false) so an accepted chute
# shows as "reached its engine" at no cost. Prints a summary; exit 1 if any finding.
set -uo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
bagnold="$(realpath "${1:-$here/build/apps/bagnold}")"
out="${2:-/tmp/bagnold-probe}"
rm -rf "$out"; mkdir -p "$out/fixtures"
fx="$out/fixtures"
export BAGNOLD_LMP=/bin/false BAGNOLD_LIGGGHTS=/bin/false

# ----- fixtures: a tiny good result and checkpoint, damaged copies, tiny preset -----
tiny_ed=(--phi 0.5 --n 256 --equilibrate 2 --average 4 --blocks 4)
"$bagnold" ed "${tiny_ed[@]}" --out "$fx/good.h5" --checkpoint "$fx/good.ckpt" --checkpoint-every 2 >/dev/null 2>&1 ||
  { echo "hostile.sh: cannot make the fixture result with $bagnold"; exit 2; }
echo "not hdf5" >"$fx/text.h5"; : >"$fx/empty.h5"
head -c 2000 "$fx/good.h5" >"$fx/truncated.h5"; head -c 100 "$fx/good.ckpt" >"$fx/truncated.ckpt"
mkdir -p "$fx/dir.h5" "$fx/emptydir" "$fx/rep_text" "$fx/rep_trunc" "$fx/rep_dup" "$fx/rep_good"
cp "$fx/text.h5" "$fx/rep_text/"; cp "$fx/truncated.h5" "$fx/rep_trunc/"
cp "$fx/good.h5" "$fx/rep_dup/a.h5"; cp "$fx/good.h5" "$fx/rep_dup/b.h5"; cp "$fx/good.h5" "$fx/rep_good/"
printf 'name = "probe"\n[ed]\nphi = [0.5]\nn = [256]\nequilibrate = 2\naverage = 4\n' >"$fx/tiny.toml"
printf 'name = "probe"\n[ed]\nphi = [nan]\nn = [256]\n' >"$fx/nan.toml"
printf 'name = "probe"\n[ed]\nphi = [0.5]\nn = [256]\nseed = 1e300\n' >"$fx/seed.toml"
printf 'name = "probe"\n[ed]\nphi = [0.5]\nn = [-256]\n' >"$fx/nneg.toml"
printf 'name = "probe"\n[chute]\ntheta = [24]\nkn = [inf]\n' >"$fx/kninf.toml"
printf 'name = "probe"\n[chute]\ntheta = [1e308]\nkn = [2e5]\n' >"$fx/theta.toml"
printf '\x00\x01\x02binary' >"$fx/binary.toml"
printf 'phi gc\n0.5 nan\n0.6 3\n' >"$fx/gc_nan.txt"

n=0; findings=0
declare -A count=()
log="$out/findings.txt"; : >"$log"
flag() {  # CLASS WHAT
  count[$1]=$(( ${count[$1]:-0} + 1 )); findings=$((findings + 1))
  printf '%-9s %s\n' "$1" "$2" >>"$log"
}

# probe EXPECT ARGS...: EXPECT is bad (nonsense: must be refused, exit 2) or ok (valid: exit 0).
probe() {
  local expect="$1"; shift
  n=$((n + 1))
  local dir="$out/run$n"; mkdir -p "$dir"
  local start end rc
  start=$(date +%s.%N)
  (cd "$dir" && timeout 60 "$bagnold" "$@" >stdout 2>stderr </dev/null); rc=$?
  end=$(date +%s.%N)
  local what="bagnold $(printf '%q ' "$@")-> $rc"
  local text; text="$(cat "$dir/stdout" "$dir/stderr")"
  local engine=0
  grep -q 'exited with\|no fix bagnold/slab summary' "$dir/stderr" && engine=1
  case "$rc" in 0|1|2) ;; *) flag exit "$what: $(head -c 200 "$dir/stderr")" ;; esac
  if [[ $expect == bad ]]; then
    if [[ $rc == 0 ]]; then flag accepted "$what"; fi
    if [[ $rc == 1 && $engine == 1 ]]; then flag accepted "$what (reached the engine)"; fi
    if [[ $rc == 2 ]] && (( $(echo "$end - $start > 3" | bc) )); then flag late "$what (refused after $(echo "$end - $start" | bc) s)"; fi
    if [[ $rc == 2 ]]; then
      local left; left="$(cd "$dir" && ls -A | grep -v '^std\(out\|err\)$' | tr '\n' ' ')"
      [[ -z "$left" ]] || flag late "$what (refused but left: $left)"
    fi
  else
    [[ $rc == 0 ]] || flag exit "$what (a valid control failed: $(head -c 200 "$dir/stderr"))"
  fi
  if grep -Eq 'std::|basic_|filesystem error|HDF5 error|terminate called|what\(\)|Segmentation|Aborted' <<<"$text"; then
    flag raw "$what: $(grep -Em1 'std::|basic_|filesystem error|HDF5 error|terminate|what\(\)' <<<"$text")"
  fi
  if [[ $rc == 0 ]]; then
    if grep -v '^#' "$dir/stdout" | grep -Eiq '(^|[^a-z_])-?(nan|inf|infinity)([^a-z_]|$)'; then
      flag nan/inf "$what: $(grep -v '^#' "$dir/stdout" | grep -Eim1 '(^|[^a-z_])-?(nan|inf)([^a-z_]|$)')"
    fi
    for h5 in "$dir"/*.h5; do
      [[ -f $h5 ]] || continue
      if h5dump -A -g /summary "$h5" 2>/dev/null | grep -Eiq '(^|[^a-z_])-?(nan|inf)([^a-z_]|$)'; then
        flag nan/inf "$what: $(basename "$h5") /summary holds nan/inf"
      fi
    done
  fi
  rm -rf "$dir"
}

# Values that are never a number of any flag.
never=(nan inf -inf 1e308 -1e308 1e999 "" abc "1 2" 0.5x 99999999999999999999999 --)

# ----- theory -----
for v in "${never[@]}" -0.1 0.64 1 0.5:0.4:0.1 0.5:0.6:-1 0.5:0.6:0 "0.5,,0.6" , 0.5: 1e-7; do probe bad theory --phi "$v"; done
for v in "${never[@]}" 0 1 1.5 -0.1; do probe bad theory --phi 0.55 --en "$v"; done
for v in "${never[@]}" -1.5 2; do probe bad theory --phi 0.55 --et "$v"; done
for v in nan inf -1 0 1e13 1e308 "" /nonexistent/gc.txt "$fx/gc_nan.txt" "$fx/binary.toml" "$fx"; do probe bad theory --phi 0.55 --gc "$v"; done
for v in xml "" JSON; do probe bad theory --format "$v"; done
probe bad theory --sensitivity --format csv
probe ok theory
probe ok theory --phi 1e-6
probe ok theory --phi 0.6399 --format json
probe ok theory --phi 0.55 --en 0.999999 --et -1
probe ok theory --phi 0.55 --gc 1e12 --sensitivity
probe ok theory --phi 0.52:0.58:0.02 --format csv

# ----- contact -----
for v in "${never[@]}" 0 -1 1e16; do probe bad contact --kn "$v"; done
for v in "${never[@]}" 0 1.5; do probe bad contact --en "$v"; done
for v in "${never[@]}" -2 1; do probe bad contact --et "$v"; done
for v in "${never[@]}" 0 -1 1/0 0/0 2/ /7 1e308/1e-308; do probe bad contact --kt-ratio "$v"; done
for v in "${never[@]}" 0 0.5 1e5; do probe bad contact --dt-fraction "$v"; done
probe bad contact --format csv
probe ok contact
probe ok contact --kn 1e15 --format json
probe ok contact --kn 1e-300
probe ok contact --en 1e-9 --et -1
probe ok contact --dt-fraction 1e4

# ----- ed -----
for flag_ in --phi --n --en --et --shear --equilibrate --average --seed --tc --blocks --checkpoint-every; do
  for v in "${never[@]}"; do probe bad ed "${tiny_ed[@]}" "$flag_" "$v"; done
done
for v in 0 -0.1 0.63 1; do probe bad ed "${tiny_ed[@]}" --phi "$v"; done
for v in 0 1 -5 2.5 3e9; do probe bad ed "${tiny_ed[@]}" --n "$v"; done
for v in 0 -0.5 1.01; do probe bad ed "${tiny_ed[@]}" --en "$v"; done
for v in -1.01 1.5; do probe bad ed "${tiny_ed[@]}" --et "$v"; done
for v in -1 2e6; do probe bad ed "${tiny_ed[@]}" --shear "$v"; done
for v in -1 2e9; do probe bad ed "${tiny_ed[@]}" --equilibrate "$v"; done
for v in 0 -1 2e9; do probe bad ed "${tiny_ed[@]}" --average "$v"; done
for v in -1 1.5 1e17; do probe bad ed "${tiny_ed[@]}" --seed "$v"; done
for v in -0.1 1 2; do probe bad ed "${tiny_ed[@]}" --tc "$v"; done
for v in 0 1 1.5 1001; do probe bad ed "${tiny_ed[@]}" --blocks "$v"; done
for v in -1 1e12; do probe bad ed "${tiny_ed[@]}" --checkpoint-every "$v"; done
for v in "" 1 1,2,3 0,1 1,0 20,1 1,nan 1e308,1 abc,1; do probe bad ed "${tiny_ed[@]}" --aspect "$v"; done
for v in heap ""; do probe bad ed "${tiny_ed[@]}" --queue "$v"; done
for v in csv ""; do probe bad ed "${tiny_ed[@]}" --format "$v"; done
for v in /proc/x.h5 /nonexistent/x.h5 / "" -x "$fx/dir.h5"; do probe bad ed "${tiny_ed[@]}" --out "$v"; done
for v in /proc/x.ckpt /nonexistent/x.ckpt / ""; do probe bad ed "${tiny_ed[@]}" --checkpoint "$v" --checkpoint-every 2; done
probe bad ed "${tiny_ed[@]}" --checkpoint "$fx/x.ckpt"
for v in /nonexistent/x.ckpt "" / "$fx" "$fx/text.h5" "$fx/empty.h5" "$fx/good.h5" "$fx/truncated.ckpt" "$fx/truncated.h5"; do probe bad ed --resume "$v"; done
probe bad ed --resume "$fx/good.ckpt" --phi 0.5
probe bad ed --shear 0 --en 0.9 --average 0
probe bad ed --shear 0 --en 0.9 --average 1000
probe bad ed --shear 0 --en 0.9 --tc 0.1
probe bad ed --shear 0 --en 0.9 --checkpoint-every 2
probe bad ed --shear 0 --en 0.9 --blocks 2
probe bad ed --phi
probe bad ed stray-word
probe ok ed "${tiny_ed[@]}"
probe ok ed "${tiny_ed[@]}" --format json --out r.h5
probe ok ed "${tiny_ed[@]}" --no-rdf --out r.h5
probe ok ed "${tiny_ed[@]}" --no-rdf --format json
probe ok ed --phi 0.62 --n 256 --equilibrate 1 --average 2 --blocks 4 --format json
probe ok ed --phi 1e-3 --n 256 --equilibrate 2 --average 4 --blocks 4 --format json
probe ok ed "${tiny_ed[@]}" --en 1e-3 --et -1 --format json
probe ok ed "${tiny_ed[@]}" --shear 1e6 --format json
probe ok ed "${tiny_ed[@]}" --tc 0.999 --format json
probe ok ed --shear 0 --en 0.9 --phi 0.3 --n 256 --format json --out c.h5
probe ok ed --shear 0 --en 1 --et -1 --phi 0.3 --n 256 --equilibrate 5 --average 20 --format json --out e.h5
probe ok ed --shear 0 --en 1 --et -1 --phi 0.3 --n 256 --equilibrate 5 --average 20
probe ok ed --resume "$fx/good.ckpt" --format json

# ----- chute (stub engine: an accepted chute reaches it and fails with exit 1) -----
stub=(--preset quick --lmp /bin/true)
for flag_ in --theta --kn --en --et --np --dt-fraction --t-equil --t-sample --u-surface --seed --kn-start --kn-from; do
  for v in "${never[@]}"; do probe bad chute "${stub[@]}" "$flag_" "$v"; done
done
for v in 0 90 -5 180; do probe bad chute "${stub[@]}" --theta "$v"; done
for v in 0 50 1e11; do probe bad chute "${stub[@]}" --kn "$v"; done
for v in 0 -1 5000 1.5; do probe bad chute "${stub[@]}" --np "$v"; done
for v in -1 1e6; do probe bad chute "${stub[@]}" --t-equil "$v"; done
for v in 0 11 1e6; do probe bad chute "${stub[@]}" --t-sample "$v"; done
for v in -5 101 -0.5; do probe bad chute "${stub[@]}" --u-surface "$v"; done
for v in 0 -1 2147483645 1.5; do probe bad chute "${stub[@]}" --seed "$v"; done
for v in -5 1e11 2e5 2e6; do probe bad chute "${stub[@]}" --kn 2e5 --kn-start "$v"; done
for v in wide ""; do probe bad chute --lmp /bin/true --preset "$v"; done
for v in foo ""; do probe bad chute "${stub[@]}" --engine "$v"; done
for v in csv ""; do probe bad chute "${stub[@]}" --format "$v"; done
for fl in --out --restart-out; do for v in /proc/x /nonexistent/x.h5 / "" -x; do probe bad chute "${stub[@]}" "$fl" "$v"; done; done
for v in /proc/w "" "$fx/text.h5" -w; do probe bad chute "${stub[@]}" --workdir "$v"; done
for v in /nonexistent/deck.lmp ""; do probe bad chute "${stub[@]}" --deck "$v"; done
for v in /nonexistent/r.restart ""; do probe bad chute "${stub[@]}" --kn 2e6 --kn-from 2e5 --restart-in "$v"; done
probe bad chute "${stub[@]}" --kn 2e6 --restart-in "$fx/text.h5" --kn-from 2e7
probe bad chute "${stub[@]}" --kn-from 2e5
probe bad chute --preset quick --lmp /nonexistent/lmp
probe bad chute --preset quick --lmp no-such-engine-on-path
probe bad chute --preset quick --engine liggghts --kn-start 2e4 --lmp /bin/true

# ----- campaign / validate -----
for v in nope "" /nonexistent.toml "$fx" "$fx/binary.toml" "$fx/nan.toml" "$fx/seed.toml" "$fx/nneg.toml" "$fx/kninf.toml" "$fx/theta.toml"; do
  probe bad campaign --preset "$v" --list
done
for v in 0 -1 1e9 abc 2000 ""; do probe bad campaign --preset "$fx/tiny.toml" --jobs "$v" --list; done
for v in 0 -1 5000 abc ""; do probe bad campaign --preset "$fx/tiny.toml" --np "$v" --list; done
for v in /proc/r "" -x "$fx/text.h5"; do probe bad campaign --preset "$fx/tiny.toml" --out "$v"; done
for v in nope ""; do probe bad campaign --preset "$fx/tiny.toml" --run "$v" --out r; done
probe bad campaign --preset "$fx/tiny.toml" --emit pbs jobs
probe bad campaign --preset "$fx/tiny.toml" --emit slurm /proc/jobs
probe bad campaign --preset "$fx/tiny.toml" --emit slurm
probe bad campaign --preset "$fx/tiny.toml" --emit slurm jobs --run ed_phi0.500_n256
for v in nope ""; do probe bad validate --preset "$v" --list; done
for v in 0 -1 2000; do probe bad validate --jobs "$v" --list; done
probe ok validate --list
probe ok campaign --preset "$fx/tiny.toml" --list
probe ok campaign --preset "$fx/tiny.toml" --out r --jobs 1

# ----- report -----
for v in /nonexistent "$fx/good.h5" "$fx/emptydir" "$fx/rep_text" "$fx/rep_trunc" "$fx/rep_dup" "$fx/rep_loop" ""; do
  probe bad report --no-figures "$v"
done
probe bad report
probe bad report "$fx/rep_good" "$fx/rep_good"
cp -r "$fx/rep_good" "$out/rep_good_copy"
probe ok report --no-figures "$out/rep_good_copy"

# ----- the top level -----
probe bad frobnicate
probe bad ""
probe bad --frobnicate
probe bad -x
probe bad ed ed

echo "hostile probe: $n invocations of $bagnold, $findings findings"
for k in accepted exit nan/inf raw late; do printf '  %-9s %d\n' "$k" "${count[$k]:-0}"; done
if (( findings > 0 )); then echo "findings ($log):"; cat "$log"; exit 1; fi
exit 0
