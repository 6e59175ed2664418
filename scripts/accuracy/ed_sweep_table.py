#!/usr/bin/env python3
"""The ED phi sweep of docs/ed.md ("phi sweep"): one `bagnold ed` run per row
(N = 500, e_n = e_t = 0.9, default 2e4 + 2e4 collisions per particle, seed 1),
next to `bagnold theory` with the run's own collision-rate g_c; prints the
markdown table.

Each run's JSON summary is kept in OUTDIR/<row>.json and reused when it is
there (a re-run skips finished rows; delete the file to redo one). Written
atomically (temporary file + rename).

    /usr/bin/python3 scripts/accuracy/ed_sweep_table.py [--bagnold build/apps/bagnold] [--out /tmp/ed_sweep]
"""
import argparse
import json
import os
import subprocess
import sys

# (phi, tc in 1/gammadot; 0 = plain hard spheres)
ROWS = [(0.52, 0), (0.53, 0), (0.54, 0), (0.55, 0), (0.56, 0), (0.57, 0), (0.58, 0), (0.60, 0),
        (0.57, 1e-5), (0.58, 1e-5),
        (0.57, 1e-4), (0.58, 1e-4), (0.59, 1e-4), (0.60, 1e-4)]


def run_json(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def ed_row(bagnold, outdir, phi, tc):
    path = os.path.join(outdir, f"phi{phi:.2f}_tc{tc:g}.json")
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    cmd = [bagnold, "ed", "--phi", str(phi), "--n", "500", "--en", "0.9", "--et", "0.9",
           "--seed", "1", "--format", "json"]
    if tc:
        cmd += ["--tc", str(tc)]
    print("running:", " ".join(cmd), file=sys.stderr, flush=True)
    # A collapsed run is a result (status "collapsed"), not a failure.
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 1) or not proc.stdout.strip():
        sys.exit(f"ed_sweep_table: {' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    res = json.loads(proc.stdout)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(res, f, indent=1, sort_keys=True)
    os.replace(tmp, path)
    return res


def fmt(x, e=None):
    if x is None:
        return "–"
    s = f"{x:.4g}"
    return s if e is None else f"{s} ± {e:.2g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bagnold", default="build/apps/bagnold")
    ap.add_argument("--out", default="/tmp/ed_sweep")
    a = ap.parse_args()
    if not os.access(a.bagnold, os.X_OK):
        sys.exit(f"ed_sweep_table: --bagnold {a.bagnold!r} is not an executable (build it first)")
    os.makedirs(a.out, exist_ok=True)
    print("| phi | model | status | T/gd^2 | B_xx | B_yy | B_zz | B_xy | g_c coll | g_c g(r) 60 bins "
          "| g_c g(r) d/1000 | Torquato | Q6 | q6 | theory T | theory B_yy | theory B_zz | theory B_xy "
          "| ED/theory B_yy | ED/theory B_xy |")
    print("|" + "---|" * 20)
    for phi, tc in ROWS:
        r = ed_row(a.bagnold, a.out, phi, tc)
        model = "plain" if not tc else f"TC {tc:g} ({100 * r.get('tc_fraction', 0):.2g} % elastic)"
        if r["status"] != "complete":
            cpp = r.get("collisions", 0) / r["n"]
            status = f"{r['status']} at {cpp:.3g} collisions/particle"
            print(f"| {phi:.2f} | {model} | {status} |" + " – |" * 8 + f" {fmt(r.get('gc_torquato'))} |"
                  + " – |" * 8)
            continue
        th = run_json([a.bagnold, "theory", "--phi", str(phi), "--gc", repr(r["gc_collision"]),
                       "--en", "0.9", "--et", "0.9", "--format", "json"])[0]
        cells = [f"{phi:.2f}", model, r["status"], fmt(r["T"], r["T_err"])]
        cells += [fmt(r[k], r[k + "_err"]) for k in ("Bxx", "Byy", "Bzz", "Bxy")]
        cells += [fmt(r["gc_collision"], r["gc_collision_err"]), fmt(r["gc_rdf"], r["gc_rdf_err"]),
                  fmt(r["gc_rdf_fine"], r["gc_rdf_fine_err"]), fmt(r["gc_torquato"]),
                  f"{r['Q6']:.3f}", f"{r['q6']:.3f}"]
        cells += [fmt(th["T"]), fmt(th["Byy"]), fmt(th["Bzz"]), fmt(th["Bxy"]),
                  f"{r['Byy'] / th['Byy']:.2f}", f"{r['Bxy'] / th['Bxy']:.2f}"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
