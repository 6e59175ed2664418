#!/usr/bin/env bash
# The time step at the stiff stages of a ladder (docs/accuracy.md, "DE: time
# step at the stiff stages"): the steady states that the stiff-dt preset's
# ladder leaves at k_n = 2e7 and 2e8 (dt = t_c/50) are each continued at
# dt = t_c/F, F = 50 20 10 5, for T_SAMPLE tau after 2 tau of ramp (at the
# same k_n) and 2 tau of re-equilibration; and, for the transients, each
# stiff stage's ramp from the stage below is repeated at the coarse steps.
# Every run is one `bagnold chute --restart-in` result file in OUT; a file
# that exists is not run again (the study resumes after an interruption).
#
#   scripts/accuracy/de_stiff_timestep.sh build/apps/bagnold studies/stiff-dt studies/stiff-dt/dt
set -euo pipefail
bagnold="$1"; ladder="$2"; out="$3"
t_sample="${T_SAMPLE:-30}"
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
s7="$w/chute_lammps_theta24_kn2e7_from2e6.restart"
s8="$w/chute_lammps_theta24_kn2e8_from2e7.restart"
s6="$w/chute_lammps_theta24_kn2e6_from2e5.restart"
for f in ${DT_FRACTIONS:-20 10 5 50}; do
  [[ -s "$s7" ]] && run "steady_kn2e7_dt$f" --kn 2e7 --restart-in "$s7" --kn-from 2e7 --dt-fraction "$f" --t-equil 2 --t-sample "$t_sample"
  [[ -s "$s6" ]] && [[ "$f" != 50 ]] && run "ramp_kn2e6to2e7_dt$f" --kn 2e7 --restart-in "$s6" --kn-from 2e6 --dt-fraction "$f" --t-equil 2 --t-sample 12
done
for f in ${DT_FRACTIONS:-20 10 5 50}; do
  [[ -s "$s8" ]] && run "steady_kn2e8_dt$f" --kn 2e8 --restart-in "$s8" --kn-from 2e8 --dt-fraction "$f" --t-equil 2 --t-sample "$t_sample"
  [[ -s "$s7" ]] && [[ "$f" != 50 ]] && run "ramp_kn2e7to2e8_dt$f" --kn 2e8 --restart-in "$s7" --kn-from 2e7 --dt-fraction "$f" --t-equil 2 --t-sample 12
done
