"""The routes side by side in phi: B(phi) of ED, DE, theory and DE shear; g_c(phi)."""
import os
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, LogLocator, NullFormatter  # noqa: E402

from fig_common import *  # noqa: E402,F401,F403


def fig_bagnold(ed, chute, th, outdir, shear=None):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.3), sharex=True)
    fig.subplots_adjust(wspace=0.28)
    comps = [("Byy", "$B_{xx}=B_{yy}$"), ("Bzz", "$B_{zz}$"), ("Bxy", "$B_{xy}$")]
    any_data = False
    handles = []
    angles, stiffnesses = set(), set()
    for i, (ax, (key, label)) in enumerate(zip(axes, comps)):
        if ed:
            ok = ed["status"] == 0
            errorbar(ax, ed["phi"][ok], ed[key][ok], errors(ed, key)[ok], fmt=ED_MARKER, color="k", ms=9,
                     capsize=3, zorder=3)
            any_data = any_data or ok.any()
        if chute:
            # DE: symbol = angle, colour = stiffness; LAMMPS open, LIGGGHTS filled.
            ok = (chute["status"] == 0) & np.isin(chute["engine"], (0, 1))
            for j in np.flatnonzero(ok):
                theta, kn, liggghts = chute["theta"][j], chute["kn"][j], chute["engine"][j] == 1
                colour = kn_colour(kn)
                errorbar(ax, chute["phi"][j:j + 1], chute[key][j:j + 1], errors(chute, key)[j:j + 1],
                         fmt=angle_marker(theta), color=colour, mfc=colour if liggghts else "none", ms=7,
                         capsize=3)
                angles.add(theta)
                stiffnesses.add(kn)
                any_data = True
        if shear and key in shear:
            # DE in homogeneous shear, coloured as the chute k_n of the same t_c gammadot.
            ok = shear["status"] == 0
            for j in np.flatnonzero(ok):
                colour = kn_colour(shear["kn_chute"][j])
                errorbar(ax, shear["phi"][j:j + 1], shear[key][j:j + 1], errors(shear, key)[j:j + 1],
                         fmt=SHEAR_MARKER, color=colour, mfc="none", ms=6, capsize=3)
                any_data = True
        if th:
            for src, style, name in [(0, "-", "theory, ED $g_c$ (collisions)"),
                                     (2, "--", "theory, Torquato $g_c$")]:
                ok = th["source"] == src
                if ok.any():
                    order = np.argsort(th["phi"][ok])
                    line, = ax.plot(th["phi"][ok][order], th[key][ok][order], style, color="k" if src == 0 else "0.5",
                                    label=name)
                    if i == 0:
                        handles.append(line)
        ax.set_yscale("log")
        log_axis(ax, "y")
        ax.set_xlabel(PHI_LABEL)
        ax.set_ylabel(label + " (m/d)")
        ax.grid(alpha=0.3)
    if not any_data:
        not_measured(axes[0], "no ED or DE run")
    if ed:
        handles.insert(0, marker_proxy(ED_MARKER, "ED (sheared hard spheres)", "k", filled=True))
    if shear and np.any(shear["status"] == 0):
        handles.append(marker_proxy(SHEAR_MARKER, "DE, homogeneous shear (colour: chute $k_n$ of its $t_c\\dot\\gamma$)",
                                    "k", filled=False))
    title = None
    if stiffnesses:
        handles += [Patch(color=kn_colour(kn), label=f"DE, $k_n$ = {sci(kn)} mg/d") for kn in sorted(stiffnesses)]
        handles += [marker_proxy(angle_marker(t), f"DE, {t:g} deg") for t in sorted(angles)]
        title = "DE (chutes): symbol = angle, colour = $k_n$; LAMMPS open, LIGGGHTS filled"
    if handles:
        fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.02), ncol=min(len(handles), 5),
                   fontsize=8, title=title, title_fontsize=8)
    fig.suptitle("Bagnold coefficients vs volume fraction")
    save(fig, outdir, "fig_bagnold_vs_phi.png")


def fig_gc(ed, outdir):
    fig, ax = plt.subplots(figsize=(6, 4.3))
    grid = np.linspace(0.40, 0.62, 200)
    ax.plot(grid, torquato(grid), "k--", label="equilibrium (Torquato)")
    if ed:
        ok = ed["status"] == 0
        errorbar(ax, ed["phi"][ok], ed["gc_collision"][ok], errors(ed, "gc_collision")[ok], fmt=ED_MARKER,
                 color="k", ms=9, capsize=3, label="ED, from the collision rate")
        errorbar(ax, ed["phi"][ok], ed["gc_rdf"][ok], errors(ed, "gc_rdf")[ok], fmt=ED_MARKER, color="tab:blue",
                 mfc="none", ms=9, capsize=3, label="ED, from g(r) at contact")
    else:
        not_measured(ax, "no ED run")
    ax.set_yscale("log")
    log_axis(ax, "y")
    ax.set_xlabel(PHI_LABEL)
    ax.set_ylabel("pair distribution at contact $g_c$ (dimensionless)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, outdir, "fig_gc_vs_phi.png")
