#!/usr/bin/env python3
"""Time to steady state of a chute.lmp run (docs/accuracy.md, "DE: run length").

Reads the screen output of bagnold-lmp -in inputs/lammps/chute.lmp (thermo
columns step time atoms ke c_vflow ...: the equilibration and measurement
runs), takes the mean flow velocity c_vflow against the time since the
flow was released (the first line of the equilibration run), and prints
  - the reference level: the mean of c_vflow over the last `ref` tau;
  - t_5: the earliest time after which every `win`-tau moving average stays
    within 5 % of the reference (for a layer that stops: the first time
    c_vflow stays below 1e-3);
  - the largest excursion and the drift of the last half.

usage: de_time_to_steady.py out.txt [out.txt ...]   (ref = 20 tau, win = 10 tau)
"""
import json
import os
import statistics
import sys


def series(path):
    t, v = [], []
    in_block = False
    for line in open(path):
        w = line.split()
        if len(w) >= 6 and w[0] == "Step" and w[4] == "c_vflow":
            in_block = True
            continue
        if in_block and len(w) >= 6:
            try:
                step, time, vflow = int(w[0]), float(w[1]), float(w[4])
            except ValueError:
                in_block = False
                continue
            if t and time <= t[-1]:
                continue
            t.append(time)
            v.append(vflow)
        elif in_block and w and w[0] == "Loop":
            in_block = False
    return t, v


def main():
    ref_tau, win = 20.0, 10.0
    print("| run | status (chute.json) | released at t | run length after release | reference u (last 20 tau) | t_5 after release | max u (time) |")
    print("|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        t, v = series(path)
        t0 = t[0]
        end = t[-1]
        ref = statistics.fmean([x for s, x in zip(t, v) if s >= end - ref_tau])
        if abs(ref) < 1e-3:
            t5 = next((s for k, s in enumerate(t) if all(abs(x) < 1e-3 for x in v[k:])), float("nan"))
            label = "stops (u < 1e-3)"
        else:
            mov = []
            for k, s in enumerate(t):
                sel = [x for s2, x in zip(t, v) if s <= s2 < s + win]
                if s + win <= end:
                    mov.append((s, statistics.fmean(sel)))
            t5 = next((s for k, (s, m) in enumerate(mov) if all(abs(m2 / ref - 1) < 0.05 for _, m2 in mov[k:])),
                      float("nan"))
            label = ""
        kmax = max(range(len(v)), key=lambda k: v[k])
        js = os.path.join(os.path.dirname(path), "chute.json")
        status = json.load(open(js))["status"] if os.path.exists(js) else "?"
        if status == "accelerating":
            t5 = float("nan")
        print(f"| {path} | {status} | {t0:.1f} | {end - t0:.0f} | {ref:.4g} {label}| {t5 - t0:.0f} | {v[kmax]:.3g} ({t[kmax] - t0:.0f}) |")


if __name__ == "__main__":
    main()
