#!/usr/bin/python3
"""Figures of a bagnold study, drawn from summary.h5 alone (never from a
program's memory). Usage: figures.py SUMMARY_H5 OUTDIR

Writes the analogues of the study's figures and prints 'wrote PATH' per file:
  fig_bagnold_vs_phi.png    B_xx(=B_yy), B_zz, B_xy vs phi: ED, DE, theory
  fig_gc_vs_phi.png         g_c from collisions and from g(r), Torquato curve
  fig_coordination_vs_kn.png  Z vs k_n per angle (the study's Fig. 2), with the
                            binary-collision estimate Z ~ nu_c t_c and the crossover t_c nu_c = 1
  fig_bagnold_vs_kn.png     B_yy and B_xy vs k_n per angle
  fig_de_over_ed_vs_kn.png  DE/ED at matched phi (slab by slab) vs k_n per angle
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
from matplotlib.ticker import FuncFormatter, LogFormatterSciNotation, LogLocator, NullFormatter  # noqa: E402

# One symbol per incline angle, as in the study's figures.
ANGLE_MARKERS = {21: "o", 22: "s", 23: "^", 24: "D", 25: "v"}
GEOMETRY = {0: "quick", 1: "narrow", 2: "paper", 3: "?"}


def angle_marker(theta):
    return ANGLE_MARKERS.get(int(round(theta)), "P")


def log_axis(ax, which="x"):
    """Decade ticks labelled 10^n; on a span of less than two decades the 2 and
    5 multiples are labelled too, so every log axis shows several values.
    Call after plotting (it reads the axis limits)."""
    axis = ax.xaxis if which == "x" else ax.yaxis
    lo, hi = ax.get_xlim() if which == "x" else ax.get_ylim()
    axis.set_major_locator(LogLocator(base=10, numticks=12))
    axis.set_major_formatter(LogFormatterSciNotation(base=10))
    axis.set_minor_locator(LogLocator(base=10, subs=np.arange(2, 10) * 0.1, numticks=12))
    if lo > 0 and hi / lo < 100:
        def minor(v, _pos):
            mant = v / 10 ** np.floor(np.log10(v) + 1e-9)
            return f"{v:g}" if round(mant) in (2, 5) and abs(mant - round(mant)) < 1e-6 else ""
        axis.set_minor_formatter(FuncFormatter(minor))
    else:
        axis.set_minor_formatter(NullFormatter())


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
            # DE by stiffness: the soft end, the stiff end and what lies between.
            lam = (chute["status"] == 0) & (chute["engine"] == 0)
            for kn in sorted(set(chute["kn"][lam])):
                ok = lam & (chute["kn"] == kn)
                ax.errorbar(chute["phi"][ok], chute[key][ok], yerr=chute[key + "_err"][ok], fmt="s",
                            capsize=3, mfc="none", label=f"DE (LAMMPS), $k_n$ = {kn:.0e}")
                any_data = True
            ok = (chute["status"] == 0) & (chute["engine"] == 1)
            if ok.any():
                ax.errorbar(chute["phi"][ok], chute[key][ok], yerr=chute[key + "_err"][ok], fmt="D",
                            capsize=3, mfc="none", label="DE (LIGGGHTS)")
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


def fig_coordination(stiff, outdir):
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    if stiff:
        for theta in sorted(set(stiff["theta"])):
            sel = stiff["theta"] == theta
            order = np.argsort(stiff["kn"][sel])
            kn = stiff["kn"][sel][order]
            line = ax.errorbar(kn, stiff["Z"][sel][order], yerr=stiff["Z_err"][sel][order],
                               fmt=angle_marker(theta) + "-", capsize=3, label=f"{theta:g} deg")
            colour = line[0].get_color()
            zb = stiff["Z_binary_ed"][sel][order]
            if np.isfinite(zb).any():
                ax.plot(kn, zb, "x--", color=colour, lw=1)
            zc = stiff["Z_binary_chute"][sel][order]
            if np.isfinite(zc).any():
                ax.plot(kn, zc, "+:", color=colour, lw=1.5, ms=9)
            kc = stiff["kn_crossover_ed"][sel][order]
            if np.isfinite(kc).any():
                ax.axvline(kc[np.isfinite(kc)][-1], color=colour, lw=0.8, alpha=0.6)
        ax.axhline(1.0, color="0.5", lw=0.8)
        ax.plot([], [], "kx--", lw=1, label=r"$\nu_c t_c$, $\nu_c$ from ED")
        ax.plot([], [], "k+:", lw=1.5, ms=9, label=r"$\nu_c t_c$, $\nu_c$ from the chute")
        ax.plot([], [], color="k", lw=0.8, alpha=0.6, label=r"$t_c \nu_c = 1$ (ED)")
        ax.set_yscale("log")
        log_axis(ax, "y")
        ax.legend(fontsize=7, ncol=2)
        geos = sorted(set(GEOMETRY[int(g)] for g in stiff["geometry"]))
        ax.set_title("geometry: " + ", ".join(geos), fontsize=9)
    else:
        not_measured(ax, "no steady LAMMPS chute")
    ax.set_xscale("log")
    log_axis(ax, "x")
    ax.set_xlabel("$k_n$ (mg/d)")
    ax.set_ylabel("mean coordination number Z")
    ax.grid(alpha=0.3, which="both")
    save(fig, outdir, "fig_coordination_vs_kn.png")


def fig_bagnold_vs_kn(stiff, outdir):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    for ax, (key, label) in zip(axes, [("Byy", "$B_{yy}$"), ("Bxy", "$B_{xy}$")]):
        if stiff:
            for theta in sorted(set(stiff["theta"])):
                sel = stiff["theta"] == theta
                order = np.argsort(stiff["kn"][sel])
                ax.errorbar(stiff["kn"][sel][order], stiff[key][sel][order], yerr=stiff[key + "_err"][sel][order],
                            fmt=angle_marker(theta) + "-", capsize=3, label=f"{theta:g} deg")
            ax.set_yscale("log")
            log_axis(ax, "y")
            ax.legend(fontsize=8)
        else:
            not_measured(ax, "no steady LAMMPS chute")
        ax.set_xscale("log")
        log_axis(ax, "x")
        ax.set_xlabel("$k_n$ (mg/d)")
        ax.set_ylabel(label + " (m/d)")
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("Bagnold coefficients of the chute bulk vs stiffness")
    save(fig, outdir, "fig_bagnold_vs_kn.png")


def fig_de_over_ed(stiff, outdir):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    for ax, (key, label) in zip(axes, [("de_ed_slab_Byy", "$B_{yy}$"), ("de_ed_slab_Bxy", "$B_{xy}$")]):
        shown = False
        if stiff:
            for theta in sorted(set(stiff["theta"])):
                sel = (stiff["theta"] == theta) & np.isfinite(stiff[key])
                if not sel.any():
                    continue
                order = np.argsort(stiff["kn"][sel])
                ax.errorbar(stiff["kn"][sel][order], stiff[key][sel][order], yerr=stiff[key + "_err"][sel][order],
                            fmt=angle_marker(theta) + "-", capsize=3, label=f"{theta:g} deg")
                shown = True
        if shown:
            ax.axhline(1.0, color="0.3", lw=0.8)
            ax.legend(fontsize=8)
        else:
            not_measured(ax, "no steady chute inside the ED phi range")
        ax.set_xscale("log")
        log_axis(ax, "x")
        ax.set_xlabel("$k_n$ (mg/d)")
        ax.set_ylabel("DE/ED " + label + " at matched $\\phi$ (slab by slab)")
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("DE over ED at the chute's volume fraction: the hard-sphere limit is DE/ED -> 1")
    save(fig, outdir, "fig_de_over_ed_vs_kn.png")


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
        ed, chute, th, stiff = table(f, "ed"), table(f, "chute"), table(f, "theory"), table(f, "stiffness")
    fig_bagnold(ed, chute, th, outdir)
    fig_gc(ed, outdir)
    fig_coordination(stiff, outdir)
    fig_bagnold_vs_kn(stiff, outdir)
    fig_de_over_ed(stiff, outdir)
    fig_force_ratio(chute, outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
