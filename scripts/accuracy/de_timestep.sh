#!/bin/sh
# DE time-step table of docs/accuracy.md ("DE: time step"): the quick chute
# (10 x 5 x 20 d, 24 deg, k_n = 2e5, 40 + 30 tau, blocks of 3 tau) at
# dt = t_c/F for each F given (default 10 20 50 100), one rank, one run at a
# time; prints one table row per F (bulk values with block errors, the top
# particle's height at the end (a launched particle shows here), steps per
# tau and the wall-clock of the 30 tau measurement).
#
#   scripts/accuracy/de_timestep.sh [path/to/bagnold-lmp] [F ...]
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
lmp=$(realpath "${1:-$here/build/plugin/lammps/bagnold-lmp}")
[ $# -gt 0 ] && shift
fractions=${*:-10 20 50 100}
work=${DE_WORK:-$(mktemp -d)}
echo "| t_c/dt | status | phi | B_xx | B_yy | B_zz | B_xy | B_xy/B_yy | Z | force ratio | top particle y | steps/tau | wall s/tau |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for f in $fractions; do
  d="$work/dt$f"
  mkdir -p "$d"
  if [ ! -f "$d/chute.json" ]; then
    (cd "$d" && "$lmp" -in "$here/inputs/lammps/chute.lmp" -log none -echo none -var theta 24 -var kn 2e5 \
       -var Lx 10 -var Lz 5 -var H 20 -var exclude 5 -var t_equil 40 -var t_sample 30 -var block_tau 3 \
       -var thermo_tau 2 -var dt_fraction "$f" > out.txt 2>&1) || { echo "F = $f failed: $d/out.txt"; exit 1; }
  fi
  wall=$(grep "^Loop time" "$d/out.txt" | tail -1 | awk '{print $4}')
  ytop=$(awk '/c_ytopc/{h=1} h&&NF>=6&&$1~/^[0-9]+$/{y=$6} END{print y}' "$d/out.txt")
  python3 - "$d/chute.json" "$f" "$wall" "$ytop" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
f, wall, ytop = float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
def e(k, fmt="{:.4g}"):
    v = j[k]
    if v["mean"] is None: return "–"
    return (fmt + " ± {:.2g}").format(v["mean"], v["err"])
steps = 1.0 / j["dt"]
print(f"| {f:g} | {j['status']} | {e('phi', '{:.4f}')} | {e('Bxx')} | {e('Byy')} | {e('Bzz')} | {e('Bxy')} | "
      f"{e('stress_ratio', '{:.4f}')} | {e('Z', '{:.3f}')} | {e('force_ratio', '{:.3f}')} | {ytop} | {steps:.0f} | "
      f"{wall / j['time_sampled']:.3f} |")
PY
done
