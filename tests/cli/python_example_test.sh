#!/usr/bin/env bash
# docs/examples/read_results.py, the example of docs/python.md, on files made
# here: two short ED runs, their summary.h5 (bagnold report --no-figures) and
# the five-line figure. Its numbers must be those bagnold printed in --format
# json for the same run (same value, read back from the result file and from
# summary.h5), and docs/python.md must quote the example verbatim. ~5 s.
set -euo pipefail
bagnold="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/results"
for phi in 0.530 0.550; do
  "$bagnold" ed --phi "$phi" --n 256 --equilibrate 500 --average 1000 --seed 1 --format json \
    --out "$work/results/ed_phi${phi}_n256.h5" >"$work/ed_$phi.json"
done
"$bagnold" report "$work/results" --no-figures >"$work/report.log"
/usr/bin/python3 "$src/docs/examples/read_results.py" "$work/results/ed_phi0.550_n256.h5" \
  "$work/results/summary.h5" "$work/bxy.png" >"$work/out.txt"
/usr/bin/python3 - "$work" "$src" <<'PY'
import json, os, sys
work, src = sys.argv[1:]
out = open(f"{work}/out.txt").read()
runs = {phi: json.load(open(f"{work}/ed_{phi}.json")) for phi in ("0.530", "0.550")}
def expect(line):
    assert line in out, f"missing line {line!r} in the example's output:\n{out}"
run = runs["0.550"]
expect("ed_phi0.550_n256.h5: kind ed, status complete")
expect("parameters: average = 1000.0, blocks = 4, ")
for k in ("Bxx", "Byy", "Bzz", "Bxy"):
    expect(f"  {k} = {run[k]:.6g} +- {run[k + '_err']:.6g}")
expect("series rdf: (60, 2) columns r,g")
expect("table ed: 2 rows, ")
# The summary's ED errors are the runs' block errors times the seed-scatter
# factor of their size (the table's column error_factor).
import h5py
with h5py.File(f"{work}/results/summary.h5") as h:
    ds = h["series"]["ed"]
    cols = ds.attrs["columns"]
    cols = (cols.decode() if isinstance(cols, bytes) else cols).split(",")
    rows = ds[()].reshape(-1, len(cols))
    factors = {round(float(row[cols.index("phi")]), 3): float(row[cols.index("error_factor")]) for row in rows}
for phi, r in runs.items():
    f = factors[round(r["phi"], 3)]
    assert f > 1, f"error_factor {f} of phi {phi}: the seed study measured a factor above 1"
    expect(f"{r['phi']:6.3f} {r['n']:5.0f}  {r['Bxy']:8.4f} +- {f * r['Bxy_err']:.4f}"
           f"  {r['gc_collision']:8.4f} +- {f * r['gc_collision_err']:.4f}")
expect(f"wrote {work}/bxy.png")
assert os.path.getsize(f"{work}/bxy.png") > 1000
example = open(f"{src}/docs/examples/read_results.py").read()
assert example in open(f"{src}/docs/python.md").read(), \
    "docs/python.md does not quote docs/examples/read_results.py verbatim"
print(out)
PY
# docs/examples/read_rheology.py on the same summary: its ED points are
# I = sqrt(rho_p / B_yy) (rho_p = 6/pi) and mu (B_xy/B_yy block by block) of what bagnold
# printed; two points give a phi(I) fit but no mu(I) fit (3 parameters).
/usr/bin/python3 "$src/docs/examples/read_rheology.py" "$work/results/summary.h5" >"$work/rheology.txt"
/usr/bin/python3 - "$work" "$src" <<'PY'
import json, math, sys
work, src = sys.argv[1:]
out = open(f"{work}/rheology.txt").read()
lines = out.splitlines()
assert "ED N = 256: 2 points" in lines, out
assert "  mu(I) fit: none" in lines, out
assert any(l.startswith("  phi(I) fit: phi_c = ") for l in lines), out
for phi in ("0.530", "0.550"):
    r = json.load(open(f"{work}/ed_{phi}.json"))
    I, mu = math.sqrt(6 / math.pi / r["Byy"]), r["mu"]
    assert any(l.startswith(f"  {I:.4f} +- ") and f"  {mu:.4f}  " in l
               for l in lines), f"no point I = {I:.4f}, mu = {mu:.4f} in:\n{out}"
example = open(f"{src}/docs/examples/read_rheology.py").read()
assert example in open(f"{src}/docs/python.md").read(), \
    "docs/python.md does not quote docs/examples/read_rheology.py verbatim"
print(out)
PY
