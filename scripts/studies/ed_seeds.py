#!/usr/bin/python3
"""The run-to-run scatter of the ED route against each run's own block error.

For every state (phi, N) of the ed-seeds campaign with at least two seeds: per
quantity, the mean over seeds, the seeds' standard deviation (the scatter a
single run's error bar should cover), the mean of the runs' block errors, and
their ratio (scatter / block error; 1 when the block error is honest).

Read from the result files (<id>.h5), not from the logs.

    /usr/bin/python3 scripts/studies/ed_seeds.py studies/ed-seeds
"""
import math
import pathlib
import statistics
import sys

import h5py

KEYS = ["Bxx", "Byy", "Bzz", "Bxy", "T", "gc_collision", "gc_rdf"]


def load(path):
    with h5py.File(path, "r") as f:
        st = f.attrs["status"]
        status = st.decode() if isinstance(st, bytes) else st
        p, s = f["parameters"].attrs, f["summary"].attrs
        num = lambda k: float(s[k]) if k in s else float("nan")
        return (float(p["phi"]), int(p["n"])), int(p["seed"]), status, {k: (num(k), num(k + "_err")) for k in KEYS}


def main(folder):
    states = {}
    for path in sorted(pathlib.Path(folder).glob("ed_*.h5")):
        state, seed, status, values = load(path)
        if status == "complete":
            states.setdefault(state, []).append((seed, values))
    print("| phi | N | seeds | quantity | mean | seed SD (%) | mean block error (%) | SD / block error |")
    print("|---|---|---|---|---|---|---|---|")
    for (phi, n), runs in sorted(states.items()):
        if len(runs) < 2:
            continue
        for k in KEYS:
            means = [v[k][0] for _, v in runs if math.isfinite(v[k][0])]
            errs = [v[k][1] for _, v in runs if math.isfinite(v[k][1])]
            if len(means) < 2 or not errs:
                continue
            m, sd, e = statistics.mean(means), statistics.stdev(means), statistics.mean(errs)
            print(f"| {phi:.2f} | {n} | {len(means)} | {k} | {m:.4g} | {100 * sd / m:.2f} | {100 * e / m:.2f} | {sd / e:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "studies/ed-seeds")
