#!/usr/bin/python3
"""Chute flows run until steady, each from two starts (below and above):
`bagnold chute --until-steady` chains of measurement windows, run round
robin one window per chain at a time, resuming where they stopped.

    scripts/studies/steady_chutes.py [--out studies/steady] [--bin DIR] [--only NAME] [--status]

A chain is one flow and one `--until-steady` run: its windows land in
OUT/<chain>.windows/ (w<k>.h5 and its state), and OUT/<chain>.h5 is the
deciding (or latest) window, the file `bagnold report OUT` reads. The study
asks for steady windows in a row over STEADY_TAU whose bulk u_x does not drift
across them (one window's force balance has an error of ~1.5 % at 30 tau, and
a flow slowing 2 % a window passes each window's own test), within a
flow-time budget per chain. Each call raises the chain's budget by one window,
so every chain advances in turn; a killed study re-runs at most the window it
was in. The states of all but a chain's last window are pruned (the command
takes a window with a later window's result as landed). A file OUT/STOP
stops the study before its next window.

The engine and decks are copied once into --bin (default /work/study-bin, not
under the clone) so that rebuilding the project never changes a running study.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(HERE / "scripts/studies"))
from study_bin import stage_bin  # noqa: E402

# Steady windows in a row that end a chain: ~150 tau without drift (a creep of
# 1 % a window, as the 24 deg DE chain from below shows, is 5 % over 5 windows).
STEADY_TAU = 150.0
FIG2_WORK = "studies/fig2/work"

# name, engine arguments (beside --theta), window tau, budget tau, the flow of window 0 and of each later one
# (bagnold chute's planned flow: a DE stage 2 + t_equil + t_sample; a built DE chute 5.2 + t_equil + t_sample
# + 14 with --kn-start; a DE chute from a state t_equil + t_sample; ED t_equil + t_sample).
# A DE start from below or above gets 1200 tau, the order the hard-sphere chute takes to settle from
# below (~1000 tau); a start from the hard spheres' own steady state begins at that flow and gets 600.
CHAINS = [
    ("de_theta24_kn2e8_below", 24, "de-stage", f"{FIG2_WORK}/chute_lammps_theta24_kn2e8_from2e7.restart", 30, 1200),
    ("de_theta24_kn2e8_above", 24, "de-built", 18.0, 30, 1200),
    ("de_theta25_kn2e8_below", 25, "de-stage", f"{FIG2_WORK}/chute_lammps_theta25_kn2e8_from2e7.restart", 30, 1200),
    ("de_theta25_kn2e8_above", 25, "de-built", 27.0, 30, 1200),
    # The decisive start: DE 2e8 from the hard-sphere chute's steady state (the last window of its chain from above).
    ("de_theta24_kn2e8_fromed", 24, "de-ed-state", "studies/steady/ed_theta24_tc2e12_above.windows/w2.ckpt", 30, 1200),
    ("de_theta25_kn2e8_fromed", 25, "de-ed-state", "studies/steady/ed_theta25_tc2e12_above.windows/w18.ckpt", 30, 600),
    # Further angles for the equal-I ruler at 2e8 (from below only: fig2's ladder chutes, which end close to steady).
    ("de_theta21_kn2e8_below", 21, "de-stage", f"{FIG2_WORK}/chute_lammps_theta21_kn2e8_from2e7.restart", 30, 300),
    ("de_theta23_kn2e8_below", 23, "de-stage", f"{FIG2_WORK}/chute_lammps_theta23_kn2e8_from2e7.restart", 30, 300),
    # The hard-sphere chute (TC of 2e12, docs/accuracy.md "ED chute: the reference"): from the deck's
    # estimate (below) and from above, 120 tau of equilibration, 60 tau windows.
    ("ed_theta24_tc2e12_below", 24, "ed", -1.0, 60, 1500),
    ("ed_theta24_tc2e12_above", 24, "ed", 18.0, 60, 1500),
    ("ed_theta25_tc2e12_below", 25, "ed", -1.0, 60, 1500),
    ("ed_theta25_tc2e12_above", 25, "ed", 27.0, 60, 1500),
]


def command(bindir, out, chain, budget):
    name, theta, kind, start, window, _ = chain
    cmd = [str(bindir / "bagnold"), "chute", "--theta", str(theta), "--preset", "narrow", "--t-sample", f"{window:g}",
           "--format", "json", "--out", str(out / f"{name}.h5"), "--until-steady", f"{budget:.6g}",
           "--steady-windows", str(steady_windows(chain))]
    if kind == "ed":
        return cmd + ["--engine", "ed", "--kn", "2e12", "--u-surface", f"{start:g}", "--t-equil", "120"]
    cmd += ["--kn", "2e8", "--dt-fraction", "20", "--lmp", str(bindir / "bagnold-lmp")]
    if kind == "de-ed-state":
        # No equilibration (bagnold chute's default from another engine's state is the preset's): the
        # question is whether the soft spheres keep the hard spheres' flow, so the flow is watched from its
        # first tau; the soft contacts' onset is in window 0, which SPEC's test judges like any other.
        return cmd + ["--ed-state-in", str(HERE / start), "--t-equil", "0",
                      "--deck", str(bindir / "inputs/lammps/chute_from_state.lmp")]
    if kind == "de-stage":
        return cmd + ["--restart-in", str(HERE / start), "--kn-from", "2e8", "--t-equil", "0",
                      "--deck", str(bindir / "inputs/lammps/chute_continue.lmp")]
    # built at 2e5 (cheap), 5 tau of flow there, ramped to 2e8 (4 tau) and 10 tau at 2e8 before the window
    return cmd + ["--kn-start", "2e5", "--u-surface", f"{start:g}", "--t-equil", "5",
                  "--deck", str(bindir / "inputs/lammps/chute.lmp")]


def steady_windows(chain):
    return max(3, round(STEADY_TAU / chain[4]))


def spans(chain):
    """The flow of window 0 and of each later window."""
    _, _, kind, _, window, _ = chain
    first = {"de-stage": 2 + 0 + window, "de-built": 5.2 + 5 + window + 14, "de-ed-state": window,
             "ed": 120 + window}[kind]
    later = 2 + window if kind.startswith("de") else window
    return first, later


def landed_windows(out, name):
    k = 0
    while (pathlib.Path(out) / f"{name}.windows" / f"w{k}.h5").exists():
        k += 1
    return k


def state_ext(chain):
    return ".ckpt" if chain[2] == "ed" else ".restart"


def prune_states(out, chain):
    """Every window's state but the last landed one's (its result says what it was)."""
    d = pathlib.Path(out) / f"{chain[0]}.windows"
    n = landed_windows(out, chain[0])
    for k in range(n - 1):
        for f in (d / f"w{k}{state_ext(chain)}", d / f"w{k}{state_ext(chain)}.json"):
            if f.exists():
                f.unlink()


def status_line(out, chain):
    p = pathlib.Path(out) / "logs" / f"{chain[0]}.json"
    if not p.exists():
        return f"{chain[0]}: not started"
    d = json.loads(p.read_text())
    u = d["until_steady"]
    return (f"{chain[0]}: {d['status']} after {u['windows']} windows ({u['flow_tau']:.0f} of {chain[5]} tau): "
            f"u_x {d['ux']:.3f} +- {d['ux_err']:.3f}, B_yy {d['Byy']:.1f} +- {d['Byy_err']:.1f}, phi {d['phi']:.4f}, "
            f"mu {d['stress_ratio']:.4f} +- {d['stress_ratio_err']:.4f}; {u['verdict']}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=str(HERE / "studies/steady"))
    ap.add_argument("--bin", default="/work/study-bin")
    ap.add_argument("--only", action="append", help="run only these chains (repeatable)")
    ap.add_argument("--status", action="store_true", help="print each chain's state, run nothing")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    chains = [c for c in CHAINS if not args.only or c[0] in args.only]
    if args.only and len(chains) != len(args.only):
        sys.exit(f"--only: unknown chain (valid: {', '.join(c[0] for c in CHAINS)})")
    if args.status:
        for c in chains:
            print(status_line(out, c))
        return
    bindir = stage_bin(pathlib.Path(args.bin))
    (out / "logs").mkdir(parents=True, exist_ok=True)
    done = set()
    while True:
        progressed = False
        for c in chains:
            if c[0] in done:
                continue
            if (out / "STOP").exists():
                print("OUT/STOP found: stopping before the next window", flush=True)
                return
            first, later = spans(c)
            n = landed_windows(out, c[0])
            flow = 0.0 if n == 0 else first + (n - 1) * later
            nxt = first if n == 0 else later
            if flow + nxt > c[5] + 1e-9:
                done.add(c[0])
                continue
            cmd = command(bindir, out, c, flow + nxt + 0.5)
            t0 = time.time()
            print(f"{time.strftime('%H:%M:%S')} {c[0]} window {n}: {' '.join(cmd[1:])}", flush=True)
            p = subprocess.run(cmd, capture_output=True, text=True)
            with open(out / "logs" / f"{c[0]}.log", "a") as log:
                log.write(p.stderr)
            if p.returncode != 0:
                print(f"{c[0]}: exit {p.returncode}: {p.stderr.strip().splitlines()[-1:]}; the chain stops here "
                      f"(rerun to retry)", flush=True)
                done.add(c[0])
                continue
            d = json.loads(p.stdout)
            tmp = out / "logs" / f".{c[0]}.json.tmp"
            tmp.write_text(json.dumps(d, indent=1, sort_keys=True))
            os.replace(tmp, out / "logs" / f"{c[0]}.json")
            prune_states(out, c)
            print(f"{status_line(out, c)} ({time.time() - t0:.0f} s)", flush=True)
            progressed = True
            if d["until_steady"]["steady"]:
                done.add(c[0])
        if not progressed:
            break
    print("all chains steady or at their budget", flush=True)


if __name__ == "__main__":
    main()
