#!/usr/bin/python3
"""The homogeneous-shear stiffness ladder: soft spheres (bagnold shear
--engine lammps) at fixed phi as t_c gammadot falls from the 2e5 mg/d chute's
equivalent to beyond the 2e8 one, beside hard spheres (bagnold shear --engine
ed) at the same phi, N and restitution.

    scripts/studies/shear_ladder.py [--out studies/shear] [--bin DIR] [--status]

Each point lands as OUT/<id>.h5 with the command's JSON in OUT/logs/<id>.json;
a point whose JSON exists is not run again (a killed study resumes at the
point it was in). Two studies may run side by side, one core each: a point
being run holds OUT/work/<id>.lock (flock), and the other study passes it by. The engine and inputs are copied once into --bin (default
/work/study-bin-shear) so that rebuilding the project never changes a
running study.
"""
import argparse
import fcntl
import json
import os
import pathlib
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(HERE / "scripts/studies"))
from study_bin import stage_bin  # noqa: E402

PHI = [0.55, 0.57, 0.52, 0.56, 0.585, 0.59]
TC_GD = [2e-3, 6.3e-4, 2e-4, 6.3e-5, 2e-5]
# The ladder runs in this order so that a study stopped early has the most phi at the stiffnesses it
# needs: the first four phi down to 6.3e-5 (the 2e8 mg/d chute's equivalent), the time-step check, the
# two densest phi, then 2e-5 (3x the cost of 6.3e-5).
FIRST_PASS = 4
STRAIN = 40
N = 500
# ED is cheap (a phi in ~2 min): 2e5 collisions per sphere keep its error well under DE's.
ED_AVERAGE = 200000
# ED at phi > 0.58 collapses without the TC model: the fig2 preset's t_c = 1e-5 / gammadot.
ED_TC = {0.585: 1e-5, 0.59: 1e-5}
# The time-step check: dt = t_c/50 against the route's t_c/20. The integration error depends on dt/t_c,
# not on t_c gammadot, so it is measured where a run costs 30 min rather than 90.
DT_CHECK = [(0.55, 6.3e-5, 50)]
# More seeds where the ruler wants B_yy to +-1.5 %: phi 0.55 at the 2e8 mg/d equivalent (one run gives +-2 %).
SEEDS = [(0.55, 6.3e-5, 2), (0.55, 6.3e-5, 3)]


def de_point(phi, tc):
    return (f"de_phi{phi:.3f}_tcgd{tc:.2g}", ["shear", "--engine", "lammps", "--phi", f"{phi:g}", "--n", str(N),
                                          "--tc-gd", f"{tc:g}", "--strain", str(STRAIN)])


def points():
    def first_pass(phis):
        for phi in phis:
            yield (f"ed_phi{phi:.3f}", ["shear", "--engine", "ed", "--phi", f"{phi:g}", "--n", str(N),
                                        "--average", str(ED_AVERAGE)]
                   + (["--tc", f"{ED_TC[phi]:g}"] if phi in ED_TC else []))
            for tc in TC_GD[:FIRST_PASS]:
                yield de_point(phi, tc)
    yield from first_pass(PHI[:4])
    for phi, tc, frac in DT_CHECK:
        yield (f"de_phi{phi:.3f}_tcgd{tc:.2g}_dt{frac}", ["shear", "--engine", "lammps", "--phi", f"{phi:g}", "--n",
                                                       str(N), "--tc-gd", f"{tc:g}", "--strain", str(STRAIN),
                                                       "--dt-fraction", str(frac)])
    for phi, tc, seed in SEEDS:
        pid, cmd = de_point(phi, tc)
        yield (f"{pid}_seed{seed}", cmd + ["--seed", str(seed)])
    yield from first_pass(PHI[4:])
    for phi in PHI:
        for tc in TC_GD[FIRST_PASS:]:
            yield de_point(phi, tc)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(HERE / "studies/shear"))
    ap.add_argument("--bin", default="/work/study-bin-shear")
    ap.add_argument("--status", action="store_true")
    ap.add_argument("--skip", action="append", default=[], help="a point id to pass by (one a study without locks runs)")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    logs = out / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    if args.status:
        for pid, _ in points():
            p = logs / f"{pid}.json"
            if p.exists():
                d = json.loads(p.read_text())
                print(pid, d.get("status"), "B_yy", d.get("Byy"), "+-", d.get("Byy_err"), "mu", d.get("mu"))
        return
    bindir = stage_bin(pathlib.Path(args.bin))
    (out / "work").mkdir(exist_ok=True)
    for pid, cmd in points():
        if (logs / f"{pid}.json").exists() or pid in args.skip:
            continue
        lock = open(out / "work" / f"{pid}.lock", "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            lock.close()
            continue  # another study is running it
        if (logs / f"{pid}.json").exists():
            lock.close()
            continue
        if (out / "STOP").exists():
            print("OUT/STOP found: stopping", flush=True)
            return
        full = [str(bindir / "bagnold")] + cmd + ["--out", str(out / f"{pid}.h5"), "--format", "json"]
        if "lammps" in cmd:
            full += ["--lmp", str(bindir / "bagnold-lmp"), "--deck", str(bindir / "inputs/lammps/shear.lmp")]
        print(f"{time.strftime('%H:%M:%S')} {pid}: {' '.join(full[1:])}", flush=True)
        t0 = time.time()
        p = subprocess.run(full, capture_output=True, text=True)
        (logs / f"{pid}.log").write_text(p.stderr)
        if p.returncode != 0:
            print(f"{pid}: exit {p.returncode}: {p.stderr.strip().splitlines()[-1:]}", flush=True)
            lock.close()
            continue
        d = json.loads(p.stdout)
        d.setdefault("wall_seconds", time.time() - t0)
        tmp = logs / f".{pid}.json.tmp"
        tmp.write_text(json.dumps(d, indent=1, sort_keys=True))
        os.replace(tmp, logs / f"{pid}.json")
        print(f"{pid}: {d.get('status')} B_yy {d.get('Byy')} +- {d.get('Byy_err')} mu {d.get('mu')} "
              f"({time.time() - t0:.0f} s)", flush=True)
        lock.close()


if __name__ == "__main__":
    main()
