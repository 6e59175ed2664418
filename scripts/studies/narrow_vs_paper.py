#!/usr/bin/python3
"""Does the narrow box (10 x 5 d) reproduce the paper's 20 x 10 d box at the
same depth H = 40? For every chute stage of the narrow-vs-paper campaign, the
fig2 campaign's stage at the same angle and stiffness (the same ladder and
stage lengths, narrow geometry) beside it: each quantity with its error, the
difference paper - narrow in percent of the paper value with the combined
error, and that difference in units of the combined error ("sigma").

Read from the result files (<id>.h5), not from the logs.

    /usr/bin/python3 scripts/studies/narrow_vs_paper.py studies/narrow-vs-paper studies/fig2
"""
import math
import pathlib
import sys

import h5py

KEYS = ["phi", "gammadot", "Bxx", "Byy", "Bzz", "Bxy", "Z", "force_ratio", "tan_theta_check"]


def load(path):
    with h5py.File(path, "r") as f:
        s, p = f["summary"].attrs, f["parameters"].attrs
        num = lambda a, k: float(a[k]) if k in a else float("nan")
        st = f.attrs["status"]
        out = {k: (num(s, k), num(s, k + "_err")) for k in KEYS}
        out.update(status=st.decode() if isinstance(st, bytes) else st, theta=num(p, "theta"), kn=num(p, "kn"),
                   preset=p["preset"].decode() if isinstance(p["preset"], bytes) else str(p["preset"]),
                   wall=num(s, "wall_seconds"))
        return out


def runs(folder):
    out = {}
    for path in sorted(pathlib.Path(folder).glob("chute_lammps_*.h5")):
        r = load(path)
        if r["status"] == "failed":
            continue
        out[(r["theta"], r["kn"], "_from" in path.stem)] = r
    return out


def main(paper_dir, narrow_dir):
    paper, narrow = runs(paper_dir), runs(narrow_dir)
    print("| theta | k_n | quantity | paper (20 x 10 d) | narrow (10 x 5 d) | paper - narrow (%) | sigma |")
    print("|---|---|---|---|---|---|---|")
    worst = []
    for key in sorted(paper):
        if key not in narrow:
            continue
        p, n = paper[key], narrow[key]
        theta, kn, _ = key
        for q in KEYS:
            (pm, pe), (nm, ne) = p[q], n[q]
            if not (math.isfinite(pm) and math.isfinite(nm)):
                continue
            comb = math.hypot(pe, ne)
            sig = (pm - nm) / comb if comb > 0 else float("nan")
            rel, rel_err = 100 * (pm - nm) / pm, 100 * comb / abs(pm)
            worst.append((abs(sig), q, theta, kn))
            print(f"| {theta:g} | {kn:.0e} | {q} | {pm:.4g} ± {pe:.2g} | {nm:.4g} ± {ne:.2g} | "
                  f"{rel:+.1f} ± {rel_err:.1f} | {sig:+.1f} |")
        print(f"| {theta:g} | {kn:.0e} | status, wall s | {p['status']}, {p['wall']:.0f} | {n['status']}, "
              f"{n['wall']:.0f} | | |")
    if worst:
        worst.sort(reverse=True)
        print()
        print("largest differences: " + ", ".join(f"{q} at {t:g} deg {k:.0e} ({s:.1f} sigma)" for s, q, t, k in worst[:5]))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
