"""The stiff end: Z, B and DE/ED against k_n per angle; the force ratio per angle."""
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


def believed(stiff):
    """Rows of the stiff-end table that are steady chutes (every row of a
    summary written before the table kept the others)."""
    flag = stiff.get("believed")
    return np.ones(len(stiff["kn"]), dtype=bool) if flag is None else flag > 0.5


def per_angle_vs_kn(ax, stiff, key, label_suffix="", with_unbelieved=False):
    """One errorbar series per angle of stiff[key] against k_n (angle symbol and
    colour); rows where the value is NaN are left out, and so are the chutes
    that are not steady unless `with_unbelieved`: then they join the angle's
    line with a hollow symbol. Returns the angles drawn."""
    drawn = []
    if not stiff:
        return drawn
    steady = believed(stiff)
    for theta in sorted(set(stiff["theta"])):
        sel = (stiff["theta"] == theta) & np.isfinite(stiff[key])
        if not with_unbelieved:
            sel &= steady
        if not sel.any():
            continue
        order = np.argsort(stiff["kn"][sel])
        kn, y, err, ok = (stiff["kn"][sel][order], stiff[key][sel][order], errors(stiff, key)[sel][order],
                          steady[sel][order])
        colour, marker = angle_colour(theta), angle_marker(theta)
        if ok.any():
            errorbar(ax, kn[ok], y[ok], err[ok], fmt=marker, color=colour, capsize=3,
                     label=f"{theta:g} deg{label_suffix}")
        if (~ok).any():
            errorbar(ax, kn[~ok], y[~ok], err[~ok], fmt=marker, color=colour, mfc="white", capsize=3,
                     label=f"{theta:g} deg, not steady" if ok.any() else f"{theta:g} deg{label_suffix}")
        ax.plot(kn, y, "-", color=colour, lw=1)
        drawn.append(theta)
    return drawn


def kn_axis(ax):
    ax.set_xscale("log")
    if not ax.has_data():
        ax.set_xlim(1e5, 1e9)  # the study's range, not an empty axis's 1..10
    # The study's stiffnesses are 2 x 10^n.
    log_axis(ax, "x", mantissas=(2,))
    ax.set_xlabel(KN_LABEL)


def ed_chute_rows(chute):
    """Rows of the event-driven chutes (engine 2) with a TC duration (k_n > 0)."""
    if not chute:
        return np.array([], dtype=int)
    return np.flatnonzero((chute["engine"] == 2) & (chute["kn"] > 0) & np.isfinite(chute["Z"]))


def fig_coordination(stiff, outdir, chute=None):
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    angles = per_angle_vs_kn(ax, stiff, "Z", with_unbelieved=True)
    ed_rows = ed_chute_rows(chute)
    for j in ed_rows:
        steady = chute["status"][j] == 0
        colour = angle_colour(chute["theta"][j])
        errorbar(ax, chute["kn"][j:j + 1], chute["Z"][j:j + 1], errors(chute, "Z")[j:j + 1], fmt=ED_MARKER,
                 color=colour, ms=10, capsize=2, mfc=colour if steady else "none")
    if angles:
        for theta in angles:
            sel = (stiff["theta"] == theta) & believed(stiff)
            order = np.argsort(stiff["kn"][sel])
            kn, colour = stiff["kn"][sel][order], angle_colour(theta)
            # The binary-collision estimates nu_c t_c carry the errors of nu_c.
            for key, fmt, ms in (("Z_binary_ed", "x--", 7), ("Z_binary_chute", "+:", 9)):
                z = stiff[key][sel][order]
                if np.isfinite(z).any():
                    errorbar(ax, kn, z, errors(stiff, key)[sel][order], fmt=fmt, color=colour, lw=1, ms=ms,
                             capsize=2)
            kc = stiff["kn_crossover_ed"][sel][order]
            if np.isfinite(kc).any():
                ax.axvline(kc[np.isfinite(kc)][-1], color=colour, lw=0.8, alpha=0.6)
        ax.axhline(1.0, color="0.5", lw=0.8)
        handles, _ = ax.get_legend_handles_labels()
        handles = [h for h in handles if not h.get_label().endswith("not steady")]
        if not believed(stiff).all():
            handles.append(marker_proxy("o", "hollow: not steady (creeping or accelerating)", "k"))
        if len(ed_rows):
            handles.append(marker_proxy(ED_MARKER, r"ED chute: $\nu_c t_c$ at the $t_c$ of $k_n$", "k", filled=True))
        handles += [marker_proxy("x", r"$\nu_c t_c$, $\nu_c$ from ED", "k", ls="--"),
                    marker_proxy("+", r"$\nu_c t_c$, $\nu_c$ from the chute", "k", ls=":"),
                    Line2D([], [], color="k", lw=0.8, alpha=0.6, label=r"$t_c \nu_c = 1$ (ED)")]
        ax.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        geos = sorted(set(GEOMETRY[int(g)] for g in stiff["geometry"]))
        ax.set_title("geometry: " + ", ".join(geos), fontsize=9)
        ax.set_yscale("log")
        log_axis(ax, "y")
    else:
        not_measured(ax, "no steady LAMMPS chute")
    kn_axis(ax)
    ax.set_ylabel("coordination number Z (contacts per particle)")
    ax.grid(alpha=0.3, which="both")
    save(fig, outdir, "fig_coordination_vs_kn.png")


def fig_bagnold_vs_kn(stiff, outdir):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    for ax, (key, label) in zip(axes, [("Byy", "$B_{yy}$"), ("Bxy", "$B_{xy}$")]):
        if per_angle_vs_kn(ax, stiff, key):
            ax.set_yscale("log")
            log_axis(ax, "y")
            ax.legend(fontsize=8)
        else:
            not_measured(ax, "no steady LAMMPS chute")
        kn_axis(ax)
        ax.set_ylabel(label + " (m/d)")
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("Bagnold coefficients of the chute bulk vs stiffness")
    save(fig, outdir, "fig_bagnold_vs_kn.png")


def fig_de_over_ed(stiff, outdir):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
    for ax, (key, label) in zip(axes, [("de_ed_slab_Byy", "$B_{yy}$"), ("de_ed_slab_Bxy", "$B_{xy}$")]):
        if per_angle_vs_kn(ax, stiff, key):
            ax.axhline(1.0, color="0.3", lw=0.8)
            ax.legend(fontsize=8)
        else:
            not_measured(ax, "no steady chute inside the ED phi range")
        kn_axis(ax)
        ax.set_ylabel(f"DE/ED ratio of {label} (dimensionless)")
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("DE over ED at the chute's volume fraction, slab by slab: the hard-sphere limit is DE/ED = 1")
    save(fig, outdir, "fig_de_over_ed_vs_kn.png")


def fig_force_ratio(chute, outdir):
    fig, ax = plt.subplots(figsize=(6, 4.3))
    ok = (chute["status"] == 0) & (chute["engine"] == 0) if chute else np.array([], dtype=bool)
    if ok.any():
        # Colour = stiffness; each point also carries its angle's symbol.
        for kn in sorted(set(chute["kn"][ok])):
            sel = np.flatnonzero(ok & (chute["kn"] == kn))
            sel = sel[np.argsort(chute["theta"][sel])]
            colour = kn_colour(kn)
            ax.plot(chute["theta"][sel], chute["force_ratio"][sel], "-", color=colour, label=f"$k_n$ = {sci(kn)} mg/d")
            for j in sel:
                errorbar(ax, chute["theta"][j:j + 1], chute["force_ratio"][j:j + 1],
                         errors(chute, "force_ratio")[j:j + 1], fmt=angle_marker(chute["theta"][j]),
                         color=colour, capsize=3)
        ax.legend(fontsize=8)
        thetas = sorted(set(chute["theta"][ok]))
        ax.set_xticks(thetas)
        ax.set_xticklabels([f"{t:g}" for t in thetas])
        if len(thetas) == 1:
            ax.set_xlim(thetas[0] - 1, thetas[0] + 1)
    else:
        not_measured(ax, "no steady LAMMPS chute")
    ax.set_xlabel(r"incline angle $\theta$ (deg)")
    ax.set_ylabel(r"force ratio $|F|_{2nd}/|F|_{max}$ (dimensionless)")
    ax.grid(alpha=0.3)
    save(fig, outdir, "fig_force_ratio_vs_theta.png")
