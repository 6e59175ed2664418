#!/usr/bin/env bash
# bagnold ed --shear 0: an unsheared box from the command line.
# 1. Elastic smooth equilibrium at phi = 0.40: the collision-rate g_c against
#    Carnahan & Starling (J. Chem. Phys. 51, 635 (1969)), g_CS = (1 - phi/2)/(1 - phi)^3
#    = 3.7037, within 1 % plus 3 of the run's own standard errors (1 %: CS is
#    itself within ~0.3 % of the exact hard-sphere fluid, and N = 500 sits
#    ~0.4 % above it, docs/ed.md); the run's error must be < 0.3 % for the test
#    to mean anything. Z and the collision rate against CS and Enskog alike.
# 2. Homogeneous cooling, e_n = 0.9: the Haff rate within 3 of its standard
#    errors of Enskog's with g_CS (Haff 1983; docs/ed.md "Homogeneous cooling").
# 3. Both outputs hold only quantities that mean something unsheared (no B_ij,
#    no shear energy balance), the HDF5 files carry their own kinds, and
#    `bagnold report` refuses a folder holding one, naming the file.
# ~10 s on an idle core.
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bagnold" ed --shear 0 --en 1 --et -1 --phi 0.40 --format json --out "$work/eq.h5" >"$work/eq.json"
"$bagnold" ed --shear 0 --en 0.9 --et -1 --phi 0.40 --format json --out "$work/cool.h5" >"$work/cool.json"
/usr/bin/python3 - "$work" <<'PY'
import json, math, sys, h5py
work = sys.argv[1]
phi = 0.40
g_cs = (1 - phi / 2) / (1 - phi) ** 3
eq = json.load(open(f"{work}/eq.json"))
assert eq["status"] == "complete" and eq["mode"] == "equilibrium", eq["status"]
for key in ("Bxx", "Byy", "Bzz", "Bxy", "Bxx_over_Byy", "dissipation", "strain", "collisions_per_strain", "tc"):
    assert key not in eq, f"equilibrium output has '{key}'"
assert abs(eq["gc_cs"] - g_cs) < 1e-12, eq["gc_cs"]
for key, ref in (("gc_collision", g_cs), ("Z", 1 + 4 * phi * g_cs), ("collision_rate", eq["collision_rate_enskog"])):
    v, e = eq[key], eq[key + "_err"]
    assert e / ref < 0.003, f"{key}: error {e} too large for a 1 % test"
    assert abs(v / ref - 1) <= 0.01 + 3 * e / ref, f"{key} = {v} +- {e}, reference {ref}"
    print(f"{key}: {v:.4f} +- {e:.4f} vs {ref:.4f} (ratio {v / ref:.4f}; within 1 %: {abs(v / ref - 1) < 0.01})")
cool = json.load(open(f"{work}/cool.json"))
assert cool["status"] == "complete" and cool["mode"] == "cooling", cool["status"]
for key in ("Bxx", "Bxy", "dissipation", "Z", "Trot0", "Trot_end"):
    assert key not in cool, f"cooling output (smooth) has '{key}'"
zeta_e = 8 * (1 - 0.9 ** 2) * phi * g_cs / math.sqrt(math.pi)
assert abs(cool["zeta_enskog_cs"] / zeta_e - 1) < 1e-9, (cool["zeta_enskog_cs"], zeta_e)
z, ze = cool["zeta"], cool["zeta_err"]
assert ze / z < 0.03, f"Haff rate error {ze} too large"
assert abs(z - zeta_e) <= 3 * ze, f"Haff rate {z} +- {ze}, Enskog {zeta_e}"
assert cool["homogeneous"], "the cooling rate drifts between the halves"
print(f"Haff rate {z:.4f} +- {ze:.4f} vs Enskog {zeta_e:.4f} (ratio {z / zeta_e:.4f} +- {ze / zeta_e:.4f})")
s = lambda v: v.decode() if isinstance(v, bytes) else str(v)
with h5py.File(f"{work}/eq.h5", "r") as f:
    assert s(f.attrs["kind"]) == "ed-equilibrium" and s(f.attrs["status"]) == "complete"
    assert "Bxy" not in f["summary"].attrs and abs(f["summary"].attrs["gc_collision"] - eq["gc_collision"]) < 1e-12
with h5py.File(f"{work}/cool.h5", "r") as f:
    assert s(f.attrs["kind"]) == "ed-cooling" and s(f.attrs["status"]) == "complete"
    ts = f["series"]["time_series"][()]
    assert ts.shape[1] == 4 and ts.shape[0] >= 90 and ts[-1, 2] < ts[0, 2] / 2, ts.shape
    assert f["series"]["segments"][()].shape == (10, 7)
PY
rc=0
"$bagnold" report "$work" >"$work/report.log" 2>&1 || rc=$?
[[ $rc -ne 0 ]] || { echo "bagnold report accepted a folder of unsheared results"; cat "$work/report.log"; exit 1; }
grep -q "cool.h5: an unsheared ED result (kind 'ed-cooling'" "$work/report.log" ||
  { echo "bagnold report: no clear refusal"; cat "$work/report.log"; exit 1; }
