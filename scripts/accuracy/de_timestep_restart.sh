#!/bin/sh
# Time step on one state (docs/accuracy.md, "DE: time step"): continue the
# same steady quick chute (the restart chute.lmp wrote, 24 deg, k_n = 2e5)
# at dt = t_c/F for each F, 2 tau segments (chute_segments.lmp), the first
# `skip` segments dropped as the adjustment to the new dt; prints the mean
# and the scatter/sqrt(n) of the per-segment bulk values (an error bar that
# is ~1.6x too small for B: docs/accuracy.md, "DE: run length").
#
#   scripts/accuracy/de_timestep_restart.sh bagnold-lmp chute.restart [F ...]   (default 10 20 50 100)
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
lmp=$(realpath "$1"); restart=$(realpath "$2"); shift 2
fractions=${*:-10 20 50 100}
nseg=${NSEG:-20}; skip=${SKIP:-5}
work=${DE_WORK:-$(mktemp -d)}
for f in $fractions; do
  d="$work/restart_dt$f"; mkdir -p "$d"
  if [ ! -f "$d/seg_$nseg.json" ]; then
    (cd "$d" && "$lmp" -in "$here/scripts/accuracy/chute_segments.lmp" -log none -echo none -var restart_in "$restart" \
       -var theta 24 -var kn 2e5 -var H 20 -var exclude 5 -var nseg "$nseg" -var seg_tau 2 -var dt_fraction "$f" \
       > out.txt 2>&1) || { echo "F = $f failed: $d/out.txt"; exit 1; }
  fi
  python3 - "$d" "$f" "$nseg" "$skip" <<'PY'
import json, math, statistics as st, sys, re
d, f, nseg, skip = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
rows = [json.load(open(f"{d}/seg_{i}.json")) for i in range(skip + 1, nseg + 1)]
def cell(k, fmt):
    v = [r[k]["mean"] for r in rows]
    return (fmt + " ± {:.2g}").format(st.fmean(v), st.stdev(v) / math.sqrt(len(v)))
text = open(f"{d}/out.txt").read()
loops = [float(x) for x in re.findall(r"Loop time of ([0-9.]+)", text)][-(nseg - skip):]
tau = sum(r["time_sampled"] for r in rows)
ytop = max(float(l.split()[5]) for l in text.splitlines() if False) if False else "–"
print(f"| {f} | {cell('phi', '{:.4f}')} | {cell('Bxx', '{:.1f}')} | {cell('Byy', '{:.1f}')} | {cell('Bzz', '{:.1f}')} | "
      f"{cell('Bxy', '{:.1f}')} | {cell('stress_ratio', '{:.4f}')} | {cell('Z', '{:.3f}')} | {cell('force_ratio', '{:.3f}')} | "
      f"{1 / rows[0]['dt']:.0f} | {sum(loops) / tau:.3f} |")
PY
done
