#!/usr/bin/python3
"""Chute flows run until steady, each from two starts (below and above), as
chains of measurement windows that resume where they stopped.

    scripts/studies/steady_chutes.py [--out studies/steady] [--bin DIR] [--only NAME]

A chain is one flow: window 0 starts it (a stiffness-ladder restart from
below, or a fast Bagnold-profile start from above), window k > 0 continues
window k-1's restart at the same stiffness.  Each window lands as
OUT/<chain>_w<k>.h5 with the chute's JSON summary in OUT/logs/; a window whose
summary exists is never run again, so a killed study re-runs at most the
window it was in.  Every chain runs to its flow-time budget: one window's
force balance has an error of ~1.5 % (30 tau), too large for SPEC.md's
max(3 sigma, 1 %) to tell a flow that is 2 % off from a steady one, so the
verdict (--status, and the report) is taken on the windows after the trend
has gone, combined.  A file OUT/STOP stops the study before its next window.

The engine and decks are copied once into --bin (default /work/study-bin, not
under the clone) so that rebuilding the project never changes a running study.
"""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(HERE / "scripts/studies"))
from study_bin import stage_bin  # noqa: E402

WINDOW_TAU = 30.0      # measurement per window (10 blocks of 3 tau)
BLOCK_TAU = 3.0        # the narrow preset's block
BUDGET_TAU = 330.0     # flow time per chain, windows included

# name, theta, k_n, dt fraction, start: ("restart", path at kn_from, kn_from) or ("us", surface velocity)
CHAINS = [
    ("de_theta24_kn2e8_below", 24, 2e8, 20, ("restart", "studies/fig2/work/chute_lammps_theta24_kn2e8_from2e7.restart", 2e8)),
    ("de_theta24_kn2e8_above", 24, 2e8, 20, ("us", 18.0)),
    ("de_theta25_kn2e8_below", 25, 2e8, 20, ("restart", "studies/fig2/work/chute_lammps_theta25_kn2e8_from2e7.restart", 2e8)),
    ("de_theta25_kn2e8_above", 25, 2e8, 20, ("us", 27.0)),
]


def steady_verdict(d):
    """(steady?, reason) of one window's summary, by SPEC.md's criterion."""
    if d.get("status") in (None, "failed", "no-flow"):
        return False, f"status {d.get('status')}"
    tc, tce = d["tan_theta_check"], d["tan_theta_check_err"]
    fb_tol = max(3 * tce, 0.01)
    fb_ok = abs(tc - 1) <= fb_tol
    t = d.get("time_sampled", WINDOW_TAU)
    blocks = t / BLOCK_TAU  # the summary's ux_trend is a slope per block
    rel = d["ux_trend"] * blocks / d["ux"]
    rel_err = d["ux_trend_err"] * blocks / d["ux"]
    # the trend passes when its slope is within 2 % over the window, allowing its own 2 sigma
    tr_ok = abs(rel) - 2 * rel_err <= 0.02
    reason = (f"force balance {tc:.4f} +- {tce:.4f} (tolerance {fb_tol:.4f}), "
              f"u_x trend {100 * rel:+.2f} +- {100 * rel_err:.2f} % over {t:.0f} tau")
    return fb_ok and tr_ok, reason


def run_window(args, bindir, chain, k):
    name, theta, kn, dtf, start = chain
    out = pathlib.Path(args.out)
    work = out / "work"
    logs = out / "logs"
    work.mkdir(parents=True, exist_ok=True)
    logs.mkdir(parents=True, exist_ok=True)
    wid = f"{name}_w{k}"
    cmd = [str(bindir / "bagnold"), "chute", "--theta", str(theta), "--kn", f"{kn:g}", "--preset", "narrow",
           "--dt-fraction", str(dtf), "--t-sample", f"{WINDOW_TAU:g}", "--format", "json",
           "--lmp", str(bindir / "bagnold-lmp"), "--out", str(out / f"{wid}.h5"),
           "--restart-out", str(work / f"{wid}.restart")]
    if k > 0:
        cmd += ["--restart-in", str(work / f"{name}_w{k - 1}.restart"), "--kn-from", f"{kn:g}", "--t-equil", "0",
                "--deck", str(bindir / "inputs/lammps/chute_continue.lmp")]
    elif start[0] == "restart":
        cmd += ["--restart-in", str(HERE / start[1]), "--kn-from", f"{start[2]:g}", "--t-equil", "0",
                "--deck", str(bindir / "inputs/lammps/chute_continue.lmp")]
    else:
        # built at 2e5 (cheap), 5 tau of flow there, ramped to kn (4 tau) and 10 tau at kn before the window
        cmd += ["--kn-start", "2e5", "--u-surface", f"{start[1]:g}", "--t-equil", "5",
                "--deck", str(bindir / "inputs/lammps/chute.lmp")]
    t0 = time.time()
    print(f"{time.strftime('%H:%M:%S')} {wid}: {' '.join(cmd[1:])}", flush=True)
    p = subprocess.run(cmd, capture_output=True, text=True)
    (logs / f"{wid}.log").write_text(p.stderr)
    if p.returncode != 0:
        print(f"{wid}: exit {p.returncode}: {p.stderr.strip().splitlines()[-1:]}", flush=True)
        return None
    d = json.loads(p.stdout)
    d["wall_seconds"] = d.get("wall_seconds", time.time() - t0)
    tmp = logs / f".{wid}.json.tmp"
    tmp.write_text(json.dumps(d, indent=1, sort_keys=True))
    os.replace(tmp, logs / f"{wid}.json")
    return d


def chain_state(out, name):
    """Windows done, flow time so far, last summary."""
    k, flow, last = 0, 0.0, None
    while (p := pathlib.Path(out, "logs", f"{name}_w{k}.json")).exists():
        last = json.loads(p.read_text())
        flow += last.get("time_sampled", WINDOW_TAU) + 2.0  # the 2 tau k_n ramp (or set-up) before each window
        k += 1
    return k, flow, last


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(HERE / "studies/steady"))
    ap.add_argument("--bin", default="/work/study-bin")
    ap.add_argument("--only", action="append", help="run only these chains (repeatable)")
    ap.add_argument("--status", action="store_true", help="print each chain's windows and verdicts, run nothing")
    args = ap.parse_args()
    chains = [c for c in CHAINS if not args.only or c[0] in args.only]
    if args.only and len(chains) != len(args.only):
        sys.exit(f"--only: unknown chain (valid: {', '.join(c[0] for c in CHAINS)})")
    if args.status:
        for c in chains:
            k = 0
            while (p := pathlib.Path(args.out, "logs", f"{c[0]}_w{k}.json")).exists():
                d = json.loads(p.read_text())
                ok, why = steady_verdict(d)
                print(f"{c[0]}_w{k}: {'STEADY' if ok else 'transient'}  B_yy {d['Byy']:.1f} +- {d['Byy_err']:.1f}  "
                      f"phi {d['phi']:.4f}  gammadot {d['gammadot']:.4f}  u_x {d['ux']:.3f}  {why}")
                k += 1
        return
    bindir = stage_bin(pathlib.Path(args.bin))
    while True:
        progressed = False
        for c in chains:  # round robin: one window of each unfinished chain in turn
            k, flow, last = chain_state(args.out, c[0])
            if flow >= BUDGET_TAU:
                continue
            if pathlib.Path(args.out, "STOP").exists():
                print("OUT/STOP found: stopping before the next window", flush=True)
                return
            d = run_window(args, bindir, c, k)
            if d is None:
                print(f"{c[0]}: window {k} failed; the chain stops here (rerun to retry)", flush=True)
                chains = [x for x in chains if x is not c]
                break
            ok, why = steady_verdict(d)
            print(f"{c[0]}_w{k}: {'steady' if ok else 'transient'}: {why} ({d['wall_seconds']:.0f} s)", flush=True)
            progressed = True
        if not progressed:
            break
    print("all chains steady or at their budget", flush=True)


if __name__ == "__main__":
    main()
