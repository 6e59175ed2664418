#!/usr/bin/env python3
"""Run-length table of docs/accuracy.md ("DE: run length").

Reads the per-segment summaries seg_<i>.json that chute_segments.lmp writes
(one fix bagnold/slab block per segment of seg_tau) and prints, for each
quantity, the mean and, for averaging windows T = k * seg_tau:
  - block: the standard error of a T-long average predicted by block
    averaging the whole series with blocks of T (sd of the block means /
    sqrt(T/seg_tau)... i.e. sd(block means) is the error of ONE T-long run);
  - the relative error of B_xy, and the shortest T giving 5 %.
Per-segment B values are averaged as a mean of ratios (the segment's
<P>/<gammadot^2>); over 2 tau gammadot is resolved to a few %, so the bias
of that against the ratio of means is O(1e-3).

usage: de_run_length.py DIR [seg_tau]
"""
import glob
import json
import math
import os
import statistics
import sys

KEYS = ["phi", "gammadot", "Bxx", "Byy", "Bzz", "Bxy", "stress_ratio", "Z", "force_ratio"]


def load(directory):
    files = glob.glob(os.path.join(directory, "seg_*.json"))
    files.sort(key=lambda f: int(os.path.basename(f)[4:-5]))
    rows = []
    for f in files:
        with open(f) as fh:
            j = json.load(fh)
        rows.append({k: (j[k]["mean"] if k in j and isinstance(j[k], dict) else None) for k in KEYS})
    return rows


def ar1_factor(values):
    """The AR(1) error factor of diagnostics/src/statistics.cpp (ar1_error_factor)."""
    n = len(values)
    if n < 6:
        return 1.0
    m = statistics.fmean(values)
    r = [v - m for v in values]
    c0 = sum(x * x for x in r)
    c1 = sum(r[k] * r[k + 1] for k in range(n - 1))
    if not c0 > 0:
        return 1.0
    rho = c1 / c0
    rho += (1 + 3 * rho) / n
    if not rho > 0:
        return 1.0
    rho = min(rho, 0.8)
    return math.sqrt((1 + rho) / (1 - rho))


def main():
    directory = sys.argv[1]
    seg_tau = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
    rows = load(directory)
    n = len(rows)
    total = n * seg_tau
    print(f"{n} segments of {seg_tau} tau = {total} tau")
    series = {k: [r[k] for r in rows] for k in KEYS}
    for k in KEYS:
        if any(v is None for v in series[k]):
            print(f"{k}: missing values, skipped")
            series[k] = None
    print("| quantity | mean over %g tau | " % total + " | ".join(
        f"err of one {m * seg_tau:g} tau run" for m in (1, 2, 5, 10, 15)) + " | err of the %g tau mean |" % total)
    print("|---" * 8 + "|")
    out = {}
    for k in KEYS:
        s = series[k]
        if s is None:
            continue
        mean = statistics.fmean(s)
        cells = []
        errs = {}
        for m in (1, 2, 5, 10, 15):
            nb = n // m
            if nb < 3:
                cells.append("–")
                continue
            blocks = [statistics.fmean(s[i * m:(i + 1) * m]) for i in range(nb)]
            sd = statistics.stdev(blocks)  # scatter of T-long averages = error of one T-long run
            errs[m] = sd
            cells.append(f"{sd:.3g} ({100 * sd / abs(mean):.1f} %)")
        # error of the whole run's mean: from the largest block size with >= 6 blocks
        m_best = max(m for m in errs if n // m >= 6)
        err_total = errs[m_best] / math.sqrt(n // m_best)
        out[k] = (mean, errs, err_total)
        print(f"| {k} | {mean:.4g} | " + " | ".join(cells) + f" | {err_total:.2g} (blocks of {m_best * seg_tau:g} tau) |")
    # The same from all overlapping windows (more windows, correlated: a
    # smoother estimate of the scatter of T-long averages), and what block
    # averaging *inside* one T-long run reports (segments as blocks: the
    # preset's error bar), averaged over the disjoint windows.
    print()
    print("| quantity | T (tau) | scatter of T-long means (disjoint) | (overlapping) | block error inside one run (blocks of %g tau) | scatter / block error |" % seg_tau)
    print("|---|---|---|---|---|---|")
    for k in ("Bxy", "Byy", "Z", "force_ratio", "stress_ratio"):
        s = series.get(k)
        if s is None:
            continue
        mean = statistics.fmean(s)
        for m in (5, 10, 15):
            nb = n // m
            if nb < 3:
                continue
            disjoint = statistics.stdev([statistics.fmean(s[i * m:(i + 1) * m]) for i in range(nb)])
            sliding = statistics.stdev([statistics.fmean(s[i:i + m]) for i in range(n - m + 1)])
            inner = statistics.fmean(statistics.stdev(s[i * m:(i + 1) * m]) / math.sqrt(m) for i in range(nb))
            print(f"| {k} | {m * seg_tau:g} | {100 * disjoint / mean:.1f} % | {100 * sliding / mean:.1f} % | "
                  f"{100 * inner / mean:.1f} % | {sliding / inner:.2f} |")
    # Block length inside one run: the error bar blocks of b report for a
    # T-long run against the scatter of T-long means (overlapping windows).
    print()
    print("| quantity | T (tau) | block (tau) | block error | scatter of T-long means | ratio | block error x AR(1) factor | ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for k in ("Bxy", "Byy", "Z", "force_ratio"):
        s = series.get(k)
        if s is None:
            continue
        mean = statistics.fmean(s)
        for w in (15, 30):
            if n < 2 * w:
                continue
            sliding = statistics.stdev([statistics.fmean(s[i:i + w]) for i in range(n - w + 1)])
            for b in (1, 2, 3, 5):
                nb = w // b
                wins = [s[i:i + w] for i in range(0, n - w + 1, w)]
                bl = [[statistics.fmean(x[j * b:(j + 1) * b]) for j in range(nb)] for x in wins]
                inner = statistics.fmean(statistics.stdev(v) / math.sqrt(nb) for v in bl)
                ar1 = statistics.fmean(statistics.stdev(v) / math.sqrt(nb) * ar1_factor(v) for v in bl)
                print(f"| {k} | {w * seg_tau:g} | {b * seg_tau:g} | {100 * inner / mean:.1f} % | "
                      f"{100 * sliding / mean:.1f} % | {sliding / inner:.2f} | {100 * ar1 / mean:.1f} % | {sliding / ar1:.2f} |")
    if "Bxy" in out:
        mean, errs, _ = out["Bxy"]
        # 1/sqrt(T) from the largest reliable block: shortest T for 5 %
        m_ref = max(m for m in errs if n // m >= 6)
        rel = errs[m_ref] / mean
        t5 = m_ref * seg_tau * (rel / 0.05) ** 2
        print(f"B_xy: relative error of one {m_ref * seg_tau:g} tau run {100 * rel:.2f} %; "
              f"5 % needs T = {t5:.3g} tau (1/sqrt(T) from there)")
        for m in sorted(errs):
            print(f"  T = {m * seg_tau:g} tau: {100 * errs[m] / mean:.2f} %  (x sqrt(T) = {100 * errs[m] / mean * math.sqrt(m * seg_tau):.2f})")


if __name__ == "__main__":
    main()
