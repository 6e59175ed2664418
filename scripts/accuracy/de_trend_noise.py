#!/usr/bin/env python3
"""How much the bulk u_x of a *steady* chute seems to change over a run: the
least-squares change (slope x window) relative to the mean, over every window
of a steady run's per-segment summaries (seg_<i>.json from chute_segments.lmp,
docs/accuracy.md "DE: run length"). Sets fix bagnold/slab's trend_relative
(diagnostics slab.hpp): a threshold below these values calls steady flows
"accelerating".

    /usr/bin/python3 scripts/accuracy/de_trend_noise.py DIR [seg_tau]
"""
import glob
import json
import os
import re
import sys

import numpy as np

directory = sys.argv[1]
seg_tau = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
files = sorted(glob.glob(os.path.join(directory, "seg_*.json")), key=lambda f: int(re.findall(r"\d+", os.path.basename(f))[0]))
u = np.array([json.load(open(f))["ux"]["mean"] for f in files])
print(f"{len(u)} segments of {seg_tau:g} tau: mean u_x {u.mean():.4g}, sd {u.std(ddof=1):.3g}")
print("| window (tau) | median | 90th percentile | max | fraction > 2 % | fraction > 5 % | fraction > 15 % |")
print("|---|---|---|---|---|---|---|")
for w in (15, 30):
    t = np.arange(w) - (w - 1) / 2
    ch = []
    for s in range(len(u) - w + 1):
        x = u[s:s + w]
        ch.append(abs((t * (x - x.mean())).sum() / (t * t).sum()) * w / abs(x.mean()))
    ch = np.array(ch)
    print(f"| {w * seg_tau:g} | {np.median(ch):.1%} | {np.percentile(ch, 90):.1%} | {ch.max():.1%} | "
          f"{(ch > 0.02).mean():.2f} | {(ch > 0.05).mean():.2f} | {(ch > 0.15).mean():.2f} |")
