#!/usr/bin/python3
"""The stiff-stage time-step table of docs/accuracy.md ("DE: time step at the
stiff stages") from the result files of the stiff-dt ladder and of
scripts/accuracy/de_stiff_timestep.sh. Per k_n, the t_c/50 reference is the
ladder's own stage (2e7) or the 2e8 reference (ref_kn2e8); each coarse-step
run continues that state. A value "agrees" when it lies within twice the
combined standard error of the reference's.

    /usr/bin/python3 scripts/accuracy/de_stiff_timestep_table.py studies/stiff-dt
"""
import glob
import math
import os
import sys

import h5py

KEYS = [("phi", 4), ("Byy", 4), ("Bxy", 4), ("Z", 3), ("force_ratio", 3), ("tan_theta_check", 4)]


def load(path):
    with h5py.File(path, "r") as f:
        s, p = f["summary"].attrs, f["parameters"].attrs
        get = lambda a, k: float(a[k]) if k in a else float("nan")
        out = {k: (get(s, k), get(s, k + "_err")) for k, _ in KEYS}
        st = f.attrs["status"]
        out["status"] = st.decode() if isinstance(st, bytes) else st
        out["kn"] = get(p, "kn")
        out["kn_from"] = get(p, "kn_from")
        out["dt_fraction"] = get(p, "dt_fraction")
        out["wall"] = get(s, "wall_seconds")
        out["time"] = get(s, "time_sampled")
        out["surface"] = get(s, "surface")
        return out


def steps_per_tau(kn, f, en=0.9):
    g = 2 * abs(math.log(en)) * math.sqrt(2 * kn) / math.sqrt(math.pi ** 2 + math.log(en) ** 2)
    return f / (math.pi / math.sqrt(2 * kn - g * g / 4))


def cell(run, ref, key, digits):
    m, e = run[key]
    if not math.isfinite(m):
        return "—"
    text = f"{m:.{digits}g} ± {e:.2g}"
    if ref is not None and run is not ref:
        rm, re_ = ref[key]
        ok = abs(m - rm) <= 2 * math.hypot(e, re_)
        text += "" if ok else " (**off**)"
    return text


def main(root):
    rows = []
    ladder7 = os.path.join(root, "chute_lammps_theta24_kn2e7_from2e6.h5")
    refs = {}
    if os.path.exists(ladder7):
        refs[2e7] = ("ladder stage 2e6 -> 2e7", load(ladder7))
    ref8 = os.path.join(root, "dt", "ref_kn2e8.h5")
    if os.path.exists(ref8):
        refs[2e8] = ("ladder stage 2e7 -> 2e8 (ref_kn2e8)", load(ref8))
    print("| k_n | run | t_c/dt | status | " + " | ".join(k for k, _ in KEYS) + " | steps/tau | wall s per tau sampled |")
    print("|---" * (len(KEYS) + 6) + "|")
    for kn in (2e7, 2e8):
        ref = refs.get(kn)
        if ref:
            rows.append((kn, ref[0], ref[1]))
        for kind in ("steady", "ramp"):
            pattern = os.path.join(root, "dt", f"{kind}_kn{'2e7' if kind == 'steady' and kn == 2e7 else ''}*.h5")
            for path in sorted(glob.glob(os.path.join(root, "dt", f"{kind}_*.h5"))):
                r = load(path)
                if r["kn"] != kn:
                    continue
                rows.append((kn, os.path.basename(path)[:-3], r))
    controls = {}
    for kn, name, r in rows:
        if name.startswith("steady") and r["dt_fraction"] == 50:
            controls[kn] = r
    for kn, name, r in rows:
        ref = controls.get(kn, refs.get(kn, (None, None))[1])
        cmp_ref = ref if name.startswith("steady") or ref is r else None
        cells = [cell(r, cmp_ref, k, d) for k, d in KEYS]
        spt = steps_per_tau(kn, r["dt_fraction"])
        per_tau = r["wall"] / r["time"] if r["time"] > 0 else float("nan")
        print(f"| {kn:.0e} | {name} | {r['dt_fraction']:g} | {r['status']} | " + " | ".join(cells) +
              f" | {spt:.3g} | {per_tau:.3g} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1])
