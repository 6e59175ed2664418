#!/usr/bin/python3
"""Figures of a bagnold study, drawn from summary.h5 alone (never from a
program's memory). Usage: figures.py SUMMARY_H5 OUTDIR

Writes the analogues of the study's figures and prints 'wrote PATH' per file:
  fig_bagnold_vs_phi.png    B_xx(=B_yy), B_zz, B_xy vs phi: ED, DE, theory
  fig_gc_vs_phi.png         g_c from collisions and from g(r), Torquato curve
  fig_coordination_vs_kn.png  Z vs k_n per angle
  fig_force_ratio_vs_theta.png  force ratio vs angle per k_n
A figure whose data are absent is still drawn, saying 'not measured'.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def table(f, name):
    """Return {column: array} for /series/<name>, or {} when empty."""
    if name not in f["series"]:
        return {}
    ds = f["series"][name]
    cols = ds.attrs.get("columns", "")
    if isinstance(cols, bytes):
        cols = cols.decode()
    cols = [c for c in cols.split(",") if c]
    data = np.asarray(ds[()], dtype=float)
    if data.size == 0 or not cols:
        return {}
    data = data.reshape(-1, len(cols))
    return {c: data[:, i] for i, c in enumerate(cols)}


def torquato(phi):
    phi = np.asarray(phi, dtype=float)
    cs = (1 - phi / 2) / (1 - phi) ** 3
    pf, pc = 0.49, 0.64
    gf = (1 - pf / 2) / (1 - pf) ** 3
    return np.where(phi <= pf, cs, gf * (pc - pf) / (pc - phi))


def not_measured(ax, what):
    ax.text(0.5, 0.5, f"not measured:\n{what}", ha="center", va="center", transform=ax.transAxes,
            fontsize=12, color="0.4")


def save(fig, outdir, name):
    path = os.path.join(outdir, name)
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)
    print("wrote " + path)


def fig_bagnold(ed, chute, th, outdir):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.3), sharex=True)
    comps = [("Byy", "$B_{xx}=B_{yy}$"), ("Bzz", "$B_{zz}$"), ("Bxy", "$B_{xy}$")]
    any_data = False
    for ax, (key, label) in zip(axes, comps):
        if ed:
            ok = ed["status"] == 0
            ax.errorbar(ed["phi"][ok], ed[key][ok], yerr=ed[key + "_err"][ok], fmt="o", capsize=3, label="ED")
            any_data = True
        if chute:
            for eng, marker, name in [(0, "s", "DE (LAMMPS)"), (1, "D", "DE (LIGGGHTS)")]:
                ok = (chute["status"] == 0) & (chute["engine"] == eng)
                if ok.any():
                    ax.errorbar(chute["phi"][ok], chute[key][ok], yerr=chute[key + "_err"][ok], fmt=marker,
                                capsize=3, mfc="none", label=name)
                    any_data = True
        if th:
            for src, style, name in [(0, "^-", "theory, ED g_c (collisions)"), (2, "--", "theory, Torquato g_c")]:
                ok = th["source"] == src
                if ok.any():
                    order = np.argsort(th["phi"][ok])
                    ax.plot(th["phi"][ok][order], th[key][ok][order], style, label=name)
        ax.set_yscale("log")
        ax.set_xlabel(r"$\phi$")
        ax.set_ylabel(label + " (m/d)")
        ax.grid(alpha=0.3)
    if not any_data:
        not_measured(axes[0], "no ED or DE run")
    axes[0].legend(fontsize=8)
    fig.suptitle("Bagnold coefficients vs volume fraction")
    save(fig, outdir, "fig_bagnold_vs_phi.png")


def fig_gc(ed, outdir):
    fig, ax = plt.subplots(figsize=(6, 4.3))
    grid = np.linspace(0.40, 0.62, 200)
    ax.plot(grid, torquato(grid), "k--", label="equilibrium (Torquato)")
    if ed:
        ok = ed["status"] == 0
        ax.plot(ed["phi"][ok], ed["gc_collision"][ok], "o", label="ED, collision rate")
        ax.errorbar(ed["phi"][ok], ed["gc_rdf"][ok], yerr=ed["gc_rdf_err"][ok], fmt="s", mfc="none",
                    capsize=3, label="ED, g(r) at contact")
    else:
        not_measured(ax, "no ED run")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel("$g_c$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, outdir, "fig_gc_vs_phi.png")


def fig_coordination(chute, outdir):
    fig, ax = plt.subplots(figsize=(6, 4.3))
    if chute and ((chute["status"] == 0) & (chute["engine"] == 0)).any():
        ok = (chute["status"] == 0) & (chute["engine"] == 0)
        for theta in sorted(set(chute["theta"][ok])):
            sel = ok & (chute["theta"] == theta)
            order = np.argsort(chute["kn"][sel])
            ax.errorbar(chute["kn"][sel][order], chute["Z"][sel][order], yerr=chute["Z_err"][sel][order],
                        fmt="o-", capsize=3, label=f"{theta:g} deg")
        ax.axhline(1.0, color="0.5", lw=0.8)
        ax.legend(fontsize=8)
    else:
        not_measured(ax, "no steady LAMMPS chute")
    ax.set_xscale("log")
    ax.set_xlabel("$k_n$ (mg/d)")
    ax.set_ylabel("mean coordination number Z")
    ax.grid(alpha=0.3)
    save(fig, outdir, "fig_coordination_vs_kn.png")


def fig_force_ratio(chute, outdir):
    fig, ax = plt.subplots(figsize=(6, 4.3))
    if chute and ((chute["status"] == 0) & (chute["engine"] == 0)).any():
        ok = (chute["status"] == 0) & (chute["engine"] == 0)
        for kn in sorted(set(chute["kn"][ok])):
            sel = ok & (chute["kn"] == kn)
            order = np.argsort(chute["theta"][sel])
            ax.errorbar(chute["theta"][sel][order], chute["force_ratio"][sel][order],
                        yerr=chute["force_ratio_err"][sel][order], fmt="o-", capsize=3, label=f"$k_n$ = {kn:.0e}")
        ax.legend(fontsize=8)
    else:
        not_measured(ax, "no steady LAMMPS chute")
    ax.set_xlabel(r"$\theta$ (deg)")
    ax.set_ylabel(r"force ratio $|F|_{2nd}/|F|_{max}$")
    ax.grid(alpha=0.3)
    save(fig, outdir, "fig_force_ratio_vs_theta.png")


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    summary, outdir = argv[1], argv[2]
    try:
        f = h5py.File(summary, "r")
    except OSError as e:
        print(f"figures.py: cannot read {summary}: {e}", file=sys.stderr)
        return 1
    with f:
        if f.attrs.get("format") not in ("bagnold-result", b"bagnold-result") or f.attrs.get("kind") not in ("summary", b"summary"):
            print(f"figures.py: {summary} is not a bagnold summary file", file=sys.stderr)
            return 1
        ed, chute, th = table(f, "ed"), table(f, "chute"), table(f, "theory")
    fig_bagnold(ed, chute, th, outdir)
    fig_gc(ed, outdir)
    fig_coordination(chute, outdir)
    fig_force_ratio(chute, outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
