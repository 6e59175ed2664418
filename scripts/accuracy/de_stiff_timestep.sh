#!/usr/bin/env bash
# The time step at the stiff stages of a ladder (docs/accuracy.md, "DE: time
# step at the stiff stages"), on the states of the stiff-dt preset's ladder
# (24 deg, narrow geometry, every stage at dt = t_c/50):
#   ref8     the 2e8 reference: the 2e7 state ramped to 2e8 at t_c/50, measured
#            30 tau from the ramp on (its block series shows the relaxation)
#   steady7  the 2e7 state continued at t_c/F, F = 20 10 5 and 50 (2 tau ramp at
#            the same k_n, 2 tau re-equilibration, T_SAMPLE tau measured): the
#            t_c/50 continuation is the control over the same window (the 24 deg
#            flow drifts slowly, so the ladder stage itself is not one)
#   steady8  the same from the 2e8 reference
#   ramp7    the transient: the 2e6 state ramped to 2e7 at t_c/F, F = 20 10 5
#   ramp8    the 2e7 state ramped to 2e8 at t_c/F, F = 20 10 5
# Every run is one `bagnold chute --restart-in` result file in
# OUT; a file that exists is not run again (the study resumes after an
# interruption). Groups run in the order given (default: all, in the order above).
#
#   scripts/accuracy/de_stiff_timestep.sh build/apps/bagnold studies/stiff-dt studies/stiff-dt/dt [group ...]
set -euo pipefail
bagnold="$1"; ladder="$2"; out="$3"; shift 3
groups=("$@")
((${#groups[@]})) || groups=(ref8 steady7 ramp7 steady8 ramp8)
t_sample="${T_SAMPLE:-30}"
fractions=(${DT_FRACTIONS:-20 10 5})
steady_fractions=(${STEADY_FRACTIONS:-20 10 5 50})
mkdir -p "$out"
run() {  # name, then bagnold chute arguments
  local name="$1"; shift
  [[ -s "$out/$name.h5" ]] && { echo "$name: done"; return 0; }
  local start=$SECONDS
  if "$bagnold" chute --preset narrow --theta 24 "$@" --out "$out/$name.h5" --format json \
       >"$out/$name.json" 2>"$out/$name.log"; then
    echo "$name: $(grep -o '"status": "[a-z-]*"' "$out/$name.json") ($((SECONDS - start)) s)"
  else
    echo "$name: failed ($((SECONDS - start)) s; $out/$name.log)"
  fi
}
w="$ladder/work"
s6="$w/chute_lammps_theta24_kn2e6_from2e5.restart"
s7="$w/chute_lammps_theta24_kn2e7_from2e6.restart"
s8="$out/ref_kn2e8.restart"
need() { [[ -s "$1" ]] || { echo "missing $1 (run the stiff-dt ladder / group ref8 first)" >&2; exit 1; }; }
for g in "${groups[@]}"; do
  case "$g" in
    ref8) need "$s7"; run ref_kn2e8 --kn 2e8 --restart-in "$s7" --kn-from 2e7 --t-equil 0 --t-sample 30 --restart-out "$s8" ;;
    steady7) need "$s7"; for f in "${steady_fractions[@]}"; do
        run "steady_kn2e7_dt$f" --kn 2e7 --restart-in "$s7" --kn-from 2e7 --dt-fraction "$f" --t-equil 2 --t-sample "$t_sample"; done ;;
    steady8) need "$s8"; for f in "${steady_fractions[@]}"; do
        run "steady_kn2e8_dt$f" --kn 2e8 --restart-in "$s8" --kn-from 2e8 --dt-fraction "$f" --t-equil 2 --t-sample "$t_sample"; done ;;
    ramp7) need "$s6"; for f in "${fractions[@]}"; do
        run "ramp_kn2e6to2e7_dt$f" --kn 2e7 --restart-in "$s6" --kn-from 2e6 --dt-fraction "$f" --t-equil 2 --t-sample 15; done ;;
    ramp8) need "$s7"; for f in "${fractions[@]}"; do
        run "ramp_kn2e7to2e8_dt$f" --kn 2e8 --restart-in "$s7" --kn-from 2e7 --dt-fraction "$f" --t-equil 2 --t-sample 15; done ;;
    *) echo "unknown group '$g' (ref8 steady7 steady8 ramp7 ramp8)" >&2; exit 2 ;;
  esac
done
