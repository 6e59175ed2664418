#!/usr/bin/python3
"""How a ladder stage relaxes after its k_n ramp (docs/accuracy.md, "DE:
stiffness ladder"): the block series of a stage measured from the end of its
ramp on (t_equil = 0, e.g. the stiff-dt preset), block by block, then the
mean of its first 5 blocks (the first ~15 tau after the ramp) and of its
blocks 6-10 against the mean of its second half, each difference in standard
errors (block scatter of the second half / sqrt(blocks)): a transient shows
as a first window many errors away from the rest.

    /usr/bin/python3 scripts/accuracy/de_ladder_relaxation.py STAGE.h5 [...]
"""
import sys

import h5py
import numpy as np

KEYS = ["phi", "Z", "force_ratio", "Byy", "Bxy", "stress_ratio", "ux"]


def attr(group, name, default=float("nan")):
    v = group.attrs.get(name, default)
    return v.decode() if isinstance(v, bytes) else v


def main(paths):
    for path in paths:
        with h5py.File(path, "r") as f:
            p, s = f["parameters"], f["summary"]
            series = {k: np.asarray(f["series"]["block_" + k][()], float) for k in KEYS
                      if "block_" + k in f["series"]}
            if "phi" not in series:
                print(f"{path}: no block series (written before fix bagnold/slab recorded them)")
                continue
            t_equil = float(attr(p, "t_equil"))
            block_tau = float(attr(s, "time_sampled")) / max(1, len(series.get("phi", [])))
            print(f"## {path}: k_n {attr(p, 'kn_from'):g} -> {attr(p, 'kn'):g}, dt = t_c/{attr(p, 'dt_fraction'):g}, "
                  f"measured from {t_equil:g} tau after the ramp, blocks of {block_tau:.3g} tau\n")
        n = len(series["phi"])
        print("| block end (tau after ramp) | " + " | ".join(KEYS) + " |")
        print("|---" * (len(KEYS) + 1) + "|")
        for b in range(n):
            t = t_equil + (b + 1) * block_tau
            print(f"| {t:.1f} | " + " | ".join(f"{series[k][b]:.4g}" for k in KEYS) + " |")
        half = n // 2
        for lo, hi in [(0, 5), (5, 10)]:
            cells = []
            for k in KEYS:
                tail = series[k][half:]
                head = series[k][lo:hi]
                sd = tail.std(ddof=1)
                err = np.hypot(sd / np.sqrt(len(tail)), sd / np.sqrt(len(head)))
                cells.append(f"{head.mean():.4g} vs {tail.mean():.4g} ({(head.mean() - tail.mean()) / err:+.1f} err)")
            t0, t1 = t_equil + lo * block_tau, t_equil + hi * block_tau
            print(f"| {t0:.0f}-{t1:.0f} tau vs the second half | " + " | ".join(cells) + " |")
        print()


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1:])
