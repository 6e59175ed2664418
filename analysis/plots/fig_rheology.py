"""mu(I) and phi(I) of every route with their fits."""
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


def mu_of_I(i, mu_s, mu_2, i_0):
    return mu_s + (mu_2 - mu_s) / (1.0 + i_0 / i)


def fit_style(row):
    """Colour and line style of a fit row: DE by k_n, ED black, theory grey."""
    route = int(row["route"])
    if route == ROUTE_DE:
        return kn_colour(row["kn"]), "-"
    return ("k", "--") if route == ROUTE_ED else ("0.5", ":")


def fig_mu_phi_of_I(rheo, fits, outdir, shear=None, local=None):
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
    fig.subplots_adjust(wspace=0.28)
    panels = [("mu", r"friction coefficient $\mu$ (dimensionless)"), ("phi", PHI_LABEL)]
    handles = []
    angles, stiffnesses, sizes = set(), set(), set()
    have_theory = False
    for ax, (key, label) in zip(axes, panels):
        if rheo and len(rheo["route"]):
            route = rheo["route"]
            for j in np.flatnonzero(route == ROUTE_DE):
                theta, kn, liggghts = rheo["theta"][j], rheo["kn"][j], rheo["engine"][j] == 1
                colour = kn_colour(kn)
                errorbar(ax, rheo["I"][j:j + 1], rheo[key][j:j + 1], errors(rheo, key)[j:j + 1],
                         xerr=errors(rheo, "I")[j:j + 1], fmt=angle_marker(theta), color=colour,
                         mfc=colour if liggghts else "none", ms=7, capsize=3)
                angles.add(theta)
                stiffnesses.add(kn)
            for n in sorted(set(rheo["n"][route == ROUTE_ED])):
                sel = (route == ROUTE_ED) & (rheo["n"] == n)
                errorbar(ax, rheo["I"][sel], rheo[key][sel], errors(rheo, key)[sel], xerr=errors(rheo, "I")[sel],
                         fmt=ED_MARKER, color="k", mfc="k" if n == 500 else "none", ms=9, capsize=3)
                sizes.add(int(n))
            sel = route == ROUTE_THEORY
            if sel.any():
                have_theory = True
                errorbar(ax, rheo["I"][sel], rheo[key][sel], errors(rheo, key)[sel], xerr=errors(rheo, "I")[sel],
                         fmt="x", color="0.5", ms=7, capsize=2)
        if local and len(local["route"]):
            # The local rheology: one small dot per bulk slab of a chute whose profile has the slabs' errors.
            for kn in sorted(set(local["kn"])):
                sel = local["kn"] == kn
                errorbar(ax, local["I"][sel], local[key][sel], errors(local, key)[sel], xerr=errors(local, "I")[sel],
                         fmt=".", color=kn_colour(kn), ms=3, capsize=0, alpha=0.5)
        if shear and len(shear["phi"]):
            # DE in homogeneous shear: I = sqrt(rho_p / B_yy), mu = B_xy/B_yy, its own phi.
            for j in np.flatnonzero(shear["status"] == 0):
                I = np.sqrt(RHO_P / shear["Byy"][j])
                I_err = 0.5 * I * shear["Byy_err"][j] / shear["Byy"][j]
                y, e = ((shear["mu"][j], shear["mu_err"][j]) if key == "mu" else (shear["phi"][j], 0.0))
                errorbar(ax, [I], [y], [e], xerr=[I_err], fmt=SHEAR_MARKER, color=kn_colour(shear["kn_chute"][j]),
                         mfc="none", ms=6, capsize=3)
        if fits and len(fits["route"]):
            for k in range(len(fits["route"])):
                row = {c: fits[c][k] for c in fits}
                colour, ls = fit_style(row)
                if key == "mu":
                    lo, hi, pars = row["mu_I_lo"], row["mu_I_hi"], (row["mu_s"], row["mu_2"], row["I_0"])
                    if not np.all(np.isfinite([lo, hi, *pars])) or not hi > lo:
                        continue
                    grid = np.geomspace(lo, hi, 100)
                    ax.plot(grid, mu_of_I(grid, *pars), ls, color=colour, lw=1.2)
                else:
                    lo, hi, phi_c, b = row["phi_I_lo"], row["phi_I_hi"], row["phi_c"], row["b"]
                    if not np.all(np.isfinite([lo, hi, phi_c, b])) or not hi > lo:
                        continue
                    grid = np.geomspace(lo, hi, 100)
                    ax.plot(grid, phi_c - b * grid, ls, color=colour, lw=1.2)
        ax.set_xscale("log")
        if not ax.has_data():
            ax.set_xlim(1e-3, 1.0)
            not_measured(ax, "no steady chute and no ED run")
        log_axis(ax, "x")
        ax.set_xlabel(I_LABEL)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, which="both")
    handles += [marker_proxy(ED_MARKER, f"ED, N = {n}", "k", filled=n == 500) for n in sorted(sizes)]
    if shear and np.any(shear["status"] == 0):
        handles.append(marker_proxy(SHEAR_MARKER, "DE, homogeneous shear", "k", filled=False))
    if have_theory:
        handles.append(marker_proxy("x", "theory (Kumaran), ED $g_c$", "0.5"))
    if local and len(local["route"]):
        handles.append(marker_proxy(".", "chute slab by slab (bulk slabs)", "k", filled=True))
    title = None
    if stiffnesses:
        handles += [Patch(color=kn_colour(kn), label=f"DE, $k_n$ = {sci(kn)} mg/d") for kn in sorted(stiffnesses)]
        handles += [marker_proxy(angle_marker(t), f"DE, {t:g} deg") for t in sorted(angles)]
        title = ("DE: symbol = angle, colour = $k_n$, LAMMPS open, LIGGGHTS filled; lines: fits over each route's "
                 "range (DE solid, ED dashed, theory dotted)")
    if handles:
        fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.01), ncol=min(len(handles), 5),
                   fontsize=8, title=title, title_fontsize=8)
    fig.suptitle(r"$\mu(I)$ and $\phi(I)$: $I$ from $\sigma_{yy}$, $\rho_p = 6/\pi$ m/d$^3$; "
                 r"every route $\mu = B_{xy}/B_{yy}$ measured (chutes: their bulk, dots: their slabs)")
    save(fig, outdir, "fig_mu_phi_of_I.png")
