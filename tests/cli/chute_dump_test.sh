#!/usr/bin/env bash
# bagnold chute --dump EVERY writes a LAMMPS text dump <out>.dump that a
# `dump custom` reader takes as it is (docs/formats.md, "Chute dumps"), for a
# short chute of the quick geometry (0.5 + 12 tau, frames every 4 tau):
#   - header items in LAMMPS's order (ITEM: TIME, TIMESTEP, NUMBER OF ATOMS,
#     BOX BOUNDS pp fm pp, ATOMS id type x y z vx vy vz radius), ids 1..N
#     sorted, radius 0.5, every sphere inside the box in x and z (LAMMPS:
#     within its neighbour skin, 0.2 d: it wraps at a neighbour-list rebuild);
#   - frames at the start of the flow, every 4 tau and the final state:
#     5 frames 4 tau apart (LAMMPS: to within its dt; ED: exactly 0, 4, 8,
#     12, 12.5);
#   - the same spheres in every frame: the deck's flowing count
#     round(0.57 Lx Lz H / (pi/6)) = 1089 of type 1 and the base (type 2)
#     at rest;
#   - the flowing spheres' mean u_x of the last frame within a factor 3 of
#     the result's bulk u_x (one frame against a 12 tau average);
#   - no .part or .tmp left, and the result file names the dump.
# Usage: chute_dump_test.sh BAGNOLD ENGINE (lammps | ed)
set -euo pipefail
bagnold="$1"
engine="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bagnold" chute --engine "$engine" --theta 24 --kn 2e5 --preset quick --t-equil 0.5 --t-sample 12 \
  --dump 4 --out "$work/run.h5" --format json > "$work/summary.json"
leftover="$(ls "$work" | grep -E '\.(part|tmp)' || true)"
[[ -z "$leftover" ]] || { echo "left behind: $leftover"; exit 1; }
/usr/bin/python3 - "$work/run.dump" "$work/run.h5" "$engine" <<'PY'
import sys
import h5py
import numpy as np

dump, result, engine = sys.argv[1:]
problems = []
lines = open(dump).read().split("\n")
frames, k = [], 0
while k < len(lines) and lines[k]:
    head = lines[k:k + 11]
    want = ["ITEM: TIME", None, "ITEM: TIMESTEP", None, "ITEM: NUMBER OF ATOMS", None, "ITEM: BOX BOUNDS pp fm pp",
            None, None, None, "ITEM: ATOMS id type x y z vx vy vz radius"]
    for i, w in enumerate(want):
        if w is not None and head[i] != w:
            sys.exit(f"line {k + i + 1}: '{head[i]}', expected '{w}'")
    n = int(head[5])
    box = np.array([[float(v) for v in head[7 + i].split()] for i in range(3)])
    rows = np.array([[float(v) for v in line.split()] for line in lines[k + 11:k + 11 + n]])
    frames.append(dict(time=float(head[1]), step=int(head[3]), n=n, box=box, rows=rows))
    k += 11 + n
if k != len(lines) - 1:
    problems.append(f"trailing text after line {k}")
times = np.array([f["time"] for f in frames])
print(f"{engine}: {len(frames)} frames at t = {times}, steps {[f['step'] for f in frames]}")
if len(frames) != 5:
    problems.append(f"{len(frames)} frames, expected 5 (start, 4, 8, 12 tau and the final state at 12.5)")
gaps = np.diff(times)
if engine == "ed":
    if not np.allclose(times, [0, 4, 8, 12, 12.5], atol=1e-9):
        problems.append(f"frame times {times}, expected 0 4 8 12 12.5")
elif len(gaps) == 4 and not (np.allclose(gaps[:3], 4, atol=0.01) and 0 < gaps[3] < 4):
    problems.append(f"frame gaps {gaps} tau, expected 4 4 4 and the rest to the end")
for f in frames:
    r = f["rows"]
    if r.shape != (f["n"], 9):
        problems.append(f"t = {f['time']}: rows {r.shape}, expected ({f['n']}, 9)")
        continue
    if not np.array_equal(r[:, 0], np.arange(1, f["n"] + 1)):
        problems.append(f"t = {f['time']}: ids not 1..N sorted")
    if not np.all(r[:, 8] == 0.5):
        problems.append(f"t = {f['time']}: a radius other than 0.5")
    for axis, col in ((0, 2), (2, 4)):
        lo, hi = f["box"][axis]
        # LAMMPS wraps a sphere back into the box only when it rebuilds its neighbour lists (skin 0.2 d).
        tol = 1e-6 if engine == "ed" else 0.2
        if not (np.all(r[:, col] >= lo - tol) and np.all(r[:, col] <= hi + tol)):
            problems.append(f"t = {f['time']}: a sphere outside the periodic box along axis {axis}")
    flowing = int(np.sum(r[:, 1] == 1))
    if flowing != 1089:
        problems.append(f"t = {f['time']}: {flowing} flowing spheres, expected 1089")
    base = r[r[:, 1] == 2]
    if len(base) == 0 or len(base) + flowing != f["n"] or np.any(base[:, 5:8] != 0):
        problems.append(f"t = {f['time']}: {len(base)} base spheres, not all at rest or other types present")
if len({f["n"] for f in frames}) != 1:
    problems.append(f"sphere counts differ between frames: {[f['n'] for f in frames]}")
with h5py.File(result, "r") as h:
    ux = float(h["summary"].attrs["ux"])
    named = h["parameters"].attrs["dump"]
    named = named.decode() if isinstance(named, bytes) else named
if named != "run.dump":
    problems.append(f"the result names the dump '{named}', not run.dump")
last = frames[-1]["rows"]
mean = last[last[:, 1] == 1, 5].mean()
print(f"{engine}: mean u_x of the last frame {mean:.4g}, result's bulk u_x {ux:.4g}")
if not (ux / 3 < mean < 3 * ux):
    problems.append(f"mean u_x {mean:.4g} of the last frame, the result's bulk u_x {ux:.4g}: not within a factor 3")
for p in problems:
    print("FAIL", p)
sys.exit(1 if problems else 0)
PY
