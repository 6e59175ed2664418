#!/usr/bin/env bash
# bagnold chute --ed-state-in: a DE chute (LAMMPS, quick, k_n = 2e5) started
# from an ED chute's checkpoint (a window's w0.ckpt of --until-steady).
#   - the run completes and records the checkpoint (ed_state_in, its
#     fingerprint) and no state_in_fingerprint: it is a chute of its own,
#     which the report counts among the chutes (not the engine cross-check);
#   - run --until-steady, its second window continues the first's restart
#     and carries no ED state; the start reads "ED state ed.windows/w0.ckpt";
#   - it flows from the hard-sphere state: its bulk phi within 0.03 of the
#     ED chute's (the same spheres 12 tau later; soft spheres at 2e5 pack
#     ~0.01 denser), its bulk u_x positive. The transfer itself (every
#     sphere's position, velocity and spin to the last digit) is
#     EdChute.CheckpointSpheresBecomeTheDeStateDataFile's.
set -euo pipefail
bagnold="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
"$bagnold" chute --engine ed --theta 24 --kn 2e10 --preset quick --u-surface 6 --t-equil 2 --t-sample 12 \
  --until-steady 14 --format json --out "$work/ed.h5" >"$work/ed.json" 2>"$work/ed.err"
ckpt="$work/ed.windows/w0.ckpt"
[[ -f "$ckpt" ]] || { echo "the ED window kept no checkpoint"; ls "$work/ed.windows"; exit 1; }
# Two windows (--until-steady): the second continues the first's restart and carries no ED state.
"$bagnold" chute --theta 24 --kn 2e5 --preset quick --ed-state-in "$ckpt" --t-equil 0 --t-sample 12 --format json \
  --until-steady 26 --steady-windows 2 --out "$work/de.h5" >"$work/de.json" 2>"$work/de.err" ||
  { echo "the DE chute from the ED state failed"; cat "$work/de.err"; exit 1; }
cp "$work/de.windows/w0.h5" "$work/de0.h5"
"$py" - "$work" "$ckpt" <<'PY'
import h5py, json, os, sys
work, ckpt = sys.argv[1], sys.argv[2]
ed, de = (json.load(open(os.path.join(work, n + ".json"))) for n in ("ed", "de"))
def params(name):
    with h5py.File(os.path.join(work, name), "r") as f:
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f["parameters"].attrs.items()}
p, p1 = params("de.windows/w0.h5"), params("de.windows/w1.h5")
bad = []
if "ed_state_in" in p1 or not p1.get("restart_in", "").endswith("w0.restart"):
    bad.append(f"window 1 does not continue window 0's restart: restart_in {p1.get('restart_in')!r}, ed_state_in {p1.get('ed_state_in')!r}")
if not p.get("until_steady_start", "").startswith("ED state ed.windows/w0.ckpt"):
    bad.append(f"start {p.get('until_steady_start')!r}")
if p.get("ed_state_in") != os.path.abspath(ckpt): bad.append(f"ed_state_in {p.get('ed_state_in')!r}, not {ckpt}")
if not p.get("ed_state_in_fingerprint"): bad.append("no ed_state_in_fingerprint")
if "state_in_fingerprint" in p: bad.append("state_in_fingerprint recorded: the run would count as the cross-check")
if de["status"] in ("failed", "collapsed"): bad.append(f"status {de['status']}")
if not abs(de["phi"] - ed["phi"]) < 0.03: bad.append(f"phi {de['phi']} against the ED chute's {ed['phi']}")
if not de["ux"] > 0: bad.append(f"u_x {de['ux']}")
if bad:
    sys.exit("; ".join(bad))
print(f"DE from the ED state: phi {de['phi']:.4f} (ED {ed['phi']:.4f}), u_x {de['ux']:.3f} (ED {ed['ux']:.3f}), status {de['status']}")
PY
mkdir "$work/study"
cp "$work/ed.h5" "$work/de0.h5" "$work/study/"
"$bagnold" report "$work/study" --no-figures >"$work/report.txt" 2>&1 || { cat "$work/report.txt"; exit 1; }
grep -q "2 chute runs" "$work/report.txt" || { echo "the report does not count the DE chute among the chutes:"; head -1 "$work/report.txt"; exit 1; }
echo ok
