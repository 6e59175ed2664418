#!/usr/bin/python3
"""Figures of a bagnold study, drawn from summary.h5 alone (never from a
program's memory). Usage: figures.py SUMMARY_H5 OUTDIR

Writes the analogues of the study's figures and prints 'wrote PATH' per file:
  fig_bagnold_vs_phi.png    B_xx(=B_yy), B_zz, B_xy vs phi: ED, DE, theory
  fig_gc_vs_phi.png         g_c from collisions and from g(r), Torquato curve
  fig_coordination_vs_kn.png  Z vs k_n per angle (the study's Fig. 2; chutes that are not
                            steady hollow), with the binary-collision estimate Z ~ nu_c t_c
                            and the crossover t_c nu_c = 1; the event-driven chutes' nu_c t_c at
                            the stiffness of their TC duration (stars)
  fig_bagnold_vs_kn.png     B_yy and B_xy vs k_n per angle (steady chutes only)
  fig_de_over_ed_vs_kn.png  DE/ED at matched phi (slab by slab) vs k_n per angle
  fig_force_ratio_vs_theta.png  force ratio vs angle per k_n
  fig_profiles_de_ed.png    velocity and phi profiles per angle: DE at the stiffest k_n beside the
                            event-driven (hard-sphere) chutes of the same angle and geometry
  fig_mu_phi_of_I.png       mu(I) and phi(I): DE per k_n and angle, ED, theory at ED's g_c, with
                            the fitted mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I) and phi(I) = phi_c - b I
                            drawn over each route's fitted range (I = sqrt(rho_p/B_yy), rho_p = 6/pi)
  fig_shear_de_over_ed.png  homogeneous shear: DE/ED of B_yy, B_xy, mu, T vs t_c gammadot per phi, with
                            the fits to the k_n -> inf limit (analysis/plots/fig_shear.py)
  fig_profile_<id>.png      per steady chute with a profile (<id>: its result file's name): phi(y); u_x(y) with
                            the Bagnold fit u_0 + A [H^3/2 - (H - h)^3/2] over the bulk; T(y); Z(y)
                            of the dump's last frame (DE: overlapping pairs); sigma_yy(y) against
                            the weight above, rho_p g cos(theta) times phi integrated from y to
                            the top; sigma_xy/sigma_yy against tan(theta); the bulk shaded
  fig_snapshot_<id>.png     per steady chute with a dump (<id>.dump beside its result, bagnold
                            chute --dump): the last frame seen from the side (x-y), spheres as
                            circles of their radius coloured by u_x, the base grey
A figure whose data are absent is still drawn, saying 'not measured'.
Every simulation point has its error bar (none where the summary has no error
for it); every axis is labelled with its unit and shows at least three values;
an angle has one symbol and colour in every figure (tests/analysis/figures_test.py).
"""
import os
import sys
import types
import warnings

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, LogLocator, NullFormatter  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fig_shear  # noqa: E402

# One symbol and one colour per incline angle, the same in every figure: a
# reader who learns that a diamond is 24 deg in one figure can trust it in the
# next. Stiffness, where it is not on an axis, is a colour of its own scale.
ANGLE_MARKERS = {21: "o", 22: "s", 23: "^", 24: "D", 25: "v"}
ANGLE_COLOURS = {21: "tab:blue", 22: "tab:orange", 23: "tab:green", 24: "tab:red", 25: "tab:purple"}
# ED points and angles outside the table get symbols no angle uses.
ED_MARKER = "*"
OTHER_ANGLE_MARKER = "P"
GEOMETRY = {0: "quick", 1: "narrow", 2: "paper", 3: "?"}
KN_LABEL = "$k_n$ (mg/d)"
PHI_LABEL = r"volume fraction $\phi$ (dimensionless)"


def angle_marker(theta):
    return ANGLE_MARKERS.get(int(round(theta)), OTHER_ANGLE_MARKER)


def angle_colour(theta):
    return ANGLE_COLOURS.get(int(round(theta)), "0.35")


def kn_colour(kn):
    # A fixed scale over the study's 2e5..2e8 (not the data's range), so 2e6
    # has one colour in every study.
    x = (np.log10(kn) - np.log10(2e5)) / 3.0
    return plt.cm.viridis(0.85 * min(max(x, 0.0), 1.0))


def sci(v, plain=True):
    """2e+06 as 2x10^6; with plain, numbers that are short stay as they are."""
    if v == 0:
        return "0"
    if plain and 1e-3 <= abs(v) < 1e4:
        return f"{v:g}"
    exp = int(np.floor(np.log10(abs(v)) + 1e-9))
    mant = v / 10.0 ** exp
    if abs(mant - 1) < 1e-6:
        return f"$10^{{{exp}}}$"
    return f"${mant:g}\\times10^{{{exp}}}$"


def log_axis(ax, which="x", mantissas=(1,)):
    """Labelled ticks at mantissa x 10^n inside the axis limits, falling back to
    1, 2, 5 and then every integer mantissa until at least three values are
    labelled (LogLocator alone leaves a single label on a span of one or two
    decades). Call after plotting: it freezes the limits it reads."""
    axis = ax.xaxis if which == "x" else ax.yaxis
    lo, hi = ax.get_xlim() if which == "x" else ax.get_ylim()
    (ax.set_xlim if which == "x" else ax.set_ylim)(lo, hi)
    ticks = []
    for mants in (mantissas, (1, 2, 5), tuple(range(1, 10))):
        decades = range(int(np.floor(np.log10(lo))) - 1, int(np.ceil(np.log10(hi))) + 1)
        ticks = sorted(m * 10.0 ** e for e in decades for m in mants if lo <= m * 10.0 ** e <= hi)
        if len(ticks) >= 3:
            break
    # One notation per axis: plain numbers, or powers of ten when one tick needs them.
    plain = all(1e-3 <= t < 1e4 for t in ticks)
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_major_formatter(FuncFormatter(lambda v, _pos: sci(v, plain)))
    axis.set_minor_locator(LogLocator(base=10, subs=np.arange(1, 10), numticks=40))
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


def errors(tab, key):
    """The error column of `key`. A summary written before a value had an error
    column has none: NaN there draws no bar, where a zero would claim an exact
    value."""
    err = tab.get(key + "_err")
    return err if err is not None else np.full_like(tab[key], np.nan)


def errorbar(ax, x, y, yerr, **kw):
    """ax.errorbar where a NaN error draws no bar (matplotlib warns about the
    masked values it makes of them and about a series with no bar at all; that
    is the intent here)."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*converting a masked element to nan")
        warnings.filterwarnings("ignore", message="All-NaN (slice|axis) encountered")
        return ax.errorbar(x, y, yerr=yerr, **kw)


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


def marker_proxy(marker, label, colour="0.3", filled=False, ls="none"):
    """A legend entry for a symbol or colour code (not a data series)."""
    return Line2D([], [], ls=ls, marker=marker, color=colour, mfc=colour if filled else "none", ms=7, label=label)


SHEAR_MARKER = "D"  # DE in homogeneous shear (bagnold shear --engine lammps)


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


ROUTE_DE, ROUTE_ED, ROUTE_THEORY = 0, 1, 2
I_LABEL = r"inertial number $I = \dot\gamma d/\sqrt{P/\rho_p}$ (dimensionless)"


def ed_tc_colour(kn):
    """One colour per TC duration of an event-driven chute (its k_n): they
    are not DE stiffnesses, so not on the DE colour scale."""
    if kn <= 0:
        return "tab:gray"
    return {2e8: "tab:green", 2e10: "tab:blue"}.get(float(kn), "tab:brown")


def fig_profiles_de_ed(chute, profiles, outdir):
    """u_x(y) and phi(y) per angle: the stiffest steady LAMMPS chute and every
    event-driven chute of the same angle and geometry."""
    fig = None
    if chute and profiles:
        ed = np.flatnonzero(chute["engine"] == 2)
        angles = sorted(set(float(t) for t in chute["theta"][ed]))
        if angles:
            fig, axes = plt.subplots(2, len(angles), figsize=(3.6 * len(angles), 8.0), squeeze=False)
            for col, theta in enumerate(angles):
                ax_u, ax_p = axes[0][col], axes[1][col]
                rows = [int(j) for j in ed if chute["theta"][j] == theta]
                geo = chute["geometry"][rows[0]]
                de = np.flatnonzero((chute["engine"] == 0) & (chute["theta"] == theta) & (chute["geometry"] == geo) &
                                    (chute["status"] == 0))
                if len(de):
                    rows = [int(de[np.argmax(chute["kn"][de])])] + rows
                for j in rows:
                    sel = profiles["chute"] == j
                    if not sel.any():
                        continue  # no profile: the run collapsed or failed
                    y, phi, ux = profiles["y"][sel], profiles["phi"][sel], profiles["ux"][sel]
                    keep = phi > 0.05
                    if chute["engine"][j] == 0:
                        label, style = f"DE $k_n$ = {sci(chute['kn'][j])}", dict(color="k", ls="-", lw=1.6)
                    else:
                        from_state = bool(profiles["from_state"][sel][0]) if sel.any() else False
                        tc = "no TC" if chute["kn"][j] <= 0 else f"TC of {sci(chute['kn'][j])}"
                        label = "ED, " + tc + (", DE start" if from_state else ", own start")
                        style = dict(color=ed_tc_colour(chute["kn"][j]), ls=":" if from_state else "--", lw=1.4)
                    if chute["status"][j] != 0:
                        label += " (not steady)"
                    ax_u.plot(ux[keep], y[keep], label=label, **style)
                    ax_p.plot(phi[keep], y[keep], label=label, **style)
                ax_u.set_title(f"theta = {theta:g} deg, {GEOMETRY[int(geo)]}", fontsize=9)
                ax_u.set_xlabel(r"$u_x$ ($(g d)^{1/2}$)")
                ax_p.set_xlabel(PHI_LABEL)
                for ax in (ax_u, ax_p):
                    ax.set_ylabel("height y (d)")
                    ax.grid(alpha=0.3)
                ax_u.legend(fontsize=6, loc="lower right", framealpha=0.8)
            fig.suptitle("DE and hard-sphere (ED) chutes of the same angle, base and depth")
    if fig is None:
        fig, ax = plt.subplots(figsize=(6, 4))
        not_measured(ax, "no event-driven chute")
        ax.set_xlabel(r"$u_x$ ($(g d)^{1/2}$)")
        ax.set_ylabel("height y (d)")
    save(fig, outdir, "fig_profiles_de_ed.png")


RHO_P = 6.0 / np.pi  # particle density, m / (pi d^3 / 6)


def read_dump(path):
    """The frames of a LAMMPS text dump (dump custom): a list of dicts with
    'time' (ITEM: TIME, NaN without it), 'step', 'bounds' (3 x 2) and one
    array per ATOMS column. Raises ValueError for a file that is not one."""
    frames, lines, k = [], open(path).read().split("\n"), 0
    while k < len(lines):
        if not lines[k].strip():
            k += 1
            continue
        frame = {"time": np.nan}
        if lines[k] == "ITEM: TIME":
            frame["time"] = float(lines[k + 1])
            k += 2
        if lines[k] != "ITEM: TIMESTEP" or lines[k + 2] != "ITEM: NUMBER OF ATOMS" or \
                not lines[k + 4].startswith("ITEM: BOX BOUNDS") or not lines[k + 8].startswith("ITEM: ATOMS"):
            raise ValueError(f"{path}: not a LAMMPS text dump near line {k + 1}")
        frame["step"] = int(lines[k + 1])
        n = int(lines[k + 3])
        frame["bounds"] = np.array([[float(v) for v in lines[k + 5 + i].split()[:2]] for i in range(3)])
        cols = lines[k + 8].split()[2:]
        rows = np.array([[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + n]]).reshape(n, len(cols))
        frame.update({c: rows[:, i] for i, c in enumerate(cols)})
        frames.append(frame)
        k += 9 + n
    return frames


def contact_numbers(frame):
    """Contacts per flowing sphere (type 1) in one frame: pairs closer than
    the sum of their radii (a DE contact), x and z periodic."""
    from scipy.spatial import cKDTree
    (xlo, xhi), (ylo, yhi), (zlo, zhi) = frame["bounds"]
    pos = np.column_stack([frame["x"] - xlo, frame["y"] - ylo, frame["z"] - zlo])
    box = np.array([xhi - xlo, 4 * (yhi - ylo) + 10, zhi - zlo])  # y: a period no pair spans
    pos = np.mod(pos, box)
    tree = cKDTree(pos, boxsize=box)
    rad = frame["radius"]
    pairs = tree.query_pairs(2 * rad.max(), output_type="ndarray")
    d = pos[pairs[:, 0]] - pos[pairs[:, 1]]
    d -= box * np.round(d / box)
    touching = pairs[np.linalg.norm(d, axis=1) < rad[pairs[:, 0]] + rad[pairs[:, 1]]]
    z = np.bincount(touching.ravel(), minlength=len(rad)).astype(float)
    return z


def bagnold_fit(y, ux, base, surface, lo, hi):
    """u_x = u_0 + A [H^3/2 - (H - h)^3/2], h = y - base, H = surface - base,
    least squares over the bulk slabs: (u_0, A, H), NaN without two of them."""
    H = surface - base
    sel = (y >= lo) & (y < hi) & np.isfinite(ux)
    if not (H > 0) or sel.sum() < 2:
        return np.nan, np.nan, H
    f = H ** 1.5 - np.clip(H - (y[sel] - base), 0, None) ** 1.5
    (u0, a), *_ = np.linalg.lstsq(np.column_stack([np.ones(sel.sum()), f]), ux[sel], rcond=None)
    return u0, a, H


def chute_ids(f, n):
    """Each chute row's id: its result file's name without .h5 (summary
    parameter chute_files); chute<row> for a summary without it."""
    names = f["parameters"].attrs.get("chute_files", "") if "parameters" in f else ""
    if isinstance(names, bytes):
        names = names.decode()
    names = [x for x in names.split("\n") if x]
    if len(names) != n:
        return [f"chute{k}" for k in range(n)], None
    src = f["parameters"].attrs.get("source_dir", "")
    return [os.path.splitext(x)[0] for x in names], (src.decode() if isinstance(src, bytes) else src)


def steady_rows(chute):
    """Chutes steady by their own test (status 0, or 5: steady but not believed)."""
    if not chute:
        return []
    return [int(j) for j in np.flatnonzero((chute["status"] == 0) | (chute["status"] == 5))]


def last_frame(dump):
    if not dump or not os.path.exists(dump):
        return None
    try:
        frames = read_dump(dump)
    except (ValueError, IndexError, OSError) as e:
        print(f"figures.py: {dump}: {e}", file=sys.stderr)
        return None
    return frames[-1] if frames else None


def fig_profile(chute, profiles, j, cid, frame, outdir):
    """The six profiles of one steady chute, y vertical, the bulk shaded."""
    sel = profiles["chute"] == j if profiles else np.array([], dtype=bool)
    from matplotlib.ticker import MaxNLocator
    fig, axes = plt.subplots(1, 6, figsize=(19, 4.8))
    fig.subplots_adjust(wspace=0.42)
    theta = float(chute["theta"][j])
    engine = {0: "LAMMPS", 1: "LIGGGHTS", 2: "ED"}.get(int(chute["engine"][j]), "?")
    kn = chute["kn"][j]
    stiff = ("hard spheres" if kn <= 0 else f"TC of $k_n$ = {sci(kn)}") if engine == "ED" else f"$k_n$ = {sci(kn)}"
    title = f"{cid}: {engine}, theta = {theta:g} deg, {stiff}, {GEOMETRY.get(int(chute['geometry'][j]), '?')}"
    if chute["status"][j] == 5:
        title += " (steady, B_xy/B_yy off tan theta: not believed)"
    labels = [PHI_LABEL, r"$u_x$ ($(g d)^{1/2}$)", r"$T$ per component ($g d$)", "contacts per sphere Z (dimensionless)",
              r"$\sigma_{yy}$ ($m g / d^2$)", r"$\sigma_{xy}/\sigma_{yy}$ (dimensionless)"]
    for ax, lab in zip(axes, labels):
        ax.set_xlabel(lab, fontsize=8)
        ax.set_ylabel("height y (d)")
        ax.xaxis.set_major_locator(MaxNLocator(nbins=4, min_n_ticks=3))
        ax.grid(alpha=0.3)
    if not sel.any():
        for ax in axes:
            not_measured(ax, "no profile")
        fig.suptitle(title, fontsize=9)
        save(fig, outdir, f"fig_profile_{cid}.png")
        return
    y, phi, ux, T = profiles["y"][sel], profiles["phi"][sel], profiles["ux"][sel], profiles["T"][sel]
    pyy, pxy = profiles["Pyy"][sel], profiles["Pxy"][sel]
    surface, lo, hi = profiles["surface"][sel][0], profiles["bulk_lo"][sel][0], profiles["bulk_hi"][sel][0]
    dy = float(np.median(np.diff(y))) if len(y) > 1 else 1.0
    base = y.min() - dy / 2
    keep = phi > 0.02  # slabs the layer reaches
    for ax in axes:
        ax.axhspan(lo, hi, color="tab:blue", alpha=0.08, lw=0)
        if np.isfinite(surface):
            ax.axhline(surface, color="0.5", ls=":", lw=1)
    axes[0].plot(phi[keep], y[keep], "k-", lw=1.4, label=r"$\phi$")
    axes[0].legend(handles=[Patch(color="tab:blue", alpha=0.2, label="bulk"),
                            Line2D([], [], color="0.5", ls=":", label="free surface")], fontsize=7, loc="upper left")
    u0, a, H = bagnold_fit(y, ux, base, surface, lo, hi)
    axes[1].plot(ux[keep], y[keep], "k-", lw=1.4, label="measured")
    if np.isfinite(a):
        h = np.linspace(0, H, 80)
        axes[1].plot(u0 + a * (H ** 1.5 - (H - h) ** 1.5), base + h, "r--", lw=1.2,
                     label=f"Bagnold fit: $u_0$ = {u0:.3g}, A = {a:.3g},\nH = {H:.3g} d (surface - base)")
    axes[1].legend(fontsize=6.5, loc="upper left")
    axes[2].plot(T[keep], y[keep], "k-", lw=1.4)
    z_bulk, z_err = chute["Z"][j], chute["Z_err"][j]
    drew_z = False
    if frame is not None and engine != "ED" and all(c in frame for c in ("x", "y", "z", "radius", "type")):
        z = contact_numbers(frame)
        flowing = frame["type"] == 1
        edges = np.append(y - dy / 2, y[-1] + dy / 2)
        counts, _ = np.histogram(frame["y"][flowing], bins=edges)
        sums, _ = np.histogram(frame["y"][flowing], bins=edges, weights=z[flowing])
        zy = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
        axes[3].plot(zy, y, "k-", lw=1.4, label="last dump frame")
        drew_z = True
    if np.isfinite(z_bulk):
        # The vertical bar spans the bulk the run average is taken over.
        errorbar(axes[3], [z_bulk], [(lo + hi) / 2], [(hi - lo) / 2], xerr=[z_err], fmt="o", color="tab:red", ms=5,
                 label=f"bulk, run average: {z_bulk:.3g}" + (f" $\\pm$ {z_err:.2g}" if np.isfinite(z_err) else ""))
        drew_z = True
    if drew_z:
        axes[3].legend(fontsize=6.5, loc="upper right")
    else:
        not_measured(axes[3], "no dump frame" if engine != "ED" else "hard spheres:\nno lasting contacts")
    # Weight per area above y: rho_p g cos(theta) * integral of phi from y to the top (slab by slab, half
    # of the slab containing y).
    w = RHO_P * np.cos(np.radians(theta)) * dy * (np.cumsum(phi[::-1])[::-1] - phi / 2)
    axes[4].plot(pyy[keep], y[keep], "k-", lw=1.4, label=r"measured $\sigma_{yy}$")
    axes[4].plot(w[keep], y[keep], "r--", lw=1.2, label=r"weight above: $\rho_p g \cos\theta \int_y \phi\,dy'$")
    axes[4].legend(fontsize=6.5, loc="upper right")
    ratio = np.where(pyy > 0, pxy / np.where(pyy > 0, pyy, 1), np.nan)
    dense = keep & (phi > 0.3)
    axes[5].plot(ratio[dense], y[dense], "k-", lw=1.4, label="measured")
    axes[5].axvline(np.tan(np.radians(theta)), color="r", ls="--", lw=1.2, label=rf"$\tan\theta$ = {np.tan(np.radians(theta)):.3f}")
    axes[5].legend(fontsize=6.5, loc="upper right")
    for ax in axes:
        ax.set_ylim(base, max(surface + 3, base + 5) if np.isfinite(surface) else y.max())
    fig.suptitle(title + "\nbulk shaded; Bagnold fit over the bulk slabs, h = y - base, H from the free surface "
                 "(phi at half its maximum)", fontsize=9)
    save(fig, outdir, f"fig_profile_{cid}.png")


def fig_snapshot(chute, j, cid, frame, outdir):
    """The last frame from the side: circles of each sphere's radius in x-y,
    coloured by u_x, the base grey, nearer (larger z) on top."""
    from matplotlib.collections import EllipseCollection
    fig, ax = plt.subplots(figsize=(7.5, 6.0))
    ax.set_xlabel("flow direction x (d)")
    ax.set_ylabel("height y (d)")
    (xlo, xhi), (ylo, _), _ = frame["bounds"]
    order = np.argsort(frame["z"])
    x, y, r, vx = (frame[c][order] for c in ("x", "y", "radius", "vx"))
    base = frame["type"][order] == 2
    flow = ~base
    norm = plt.Normalize(0.0, max(float(vx[flow].max()) if flow.any() else 1.0, 1e-9))
    ax.add_collection(EllipseCollection(2 * r[base], 2 * r[base], 0, units="xy", offsets=np.column_stack([x[base], y[base]]),
                                        transOffset=ax.transData, facecolors="0.6", edgecolors="0.3", linewidths=0.3))
    coll = EllipseCollection(2 * r[flow], 2 * r[flow], 0, units="xy", offsets=np.column_stack([x[flow], y[flow]]),
                             transOffset=ax.transData, cmap="viridis", norm=norm, edgecolors="0.2", linewidths=0.3)
    coll.set_array(vx[flow])
    ax.add_collection(coll)
    fig.colorbar(coll, ax=ax, label=r"$u_x$ ($(g d)^{1/2}$)")
    ax.legend(handles=[Patch(facecolor="0.6", edgecolor="0.3", label="base (frozen)"),
                       Patch(facecolor=plt.cm.viridis(0.7), edgecolor="0.2", label=r"flowing, colour: $u_x$")],
              fontsize=7, loc="upper right", framealpha=0.8)
    top = float((y + r).max())
    ax.set_xlim(xlo - 0.6, xhi + 0.6)
    ax.set_ylim(ylo, top + 0.5)
    ax.set_aspect("equal")
    t = frame["time"]
    ax.set_title(f"{cid}: theta = {chute['theta'][j]:g} deg, last dump frame"
                 + (f" (t = {t:.4g} tau)" if np.isfinite(t) else "") + f", {len(x)} spheres, base grey", fontsize=9)
    save(fig, outdir, f"fig_snapshot_{cid}.png")


def fig_per_chute(chute, profiles, ids, source_dir, outdir):
    have = set(int(c) for c in profiles["chute"]) if profiles else set()
    for j in steady_rows(chute):
        if j not in have:
            continue  # a result without a profile (written before profiles were kept)
        cid = ids[j]
        dump = os.path.join(source_dir or outdir, cid + ".dump")
        frame = last_frame(dump)
        fig_profile(chute, profiles, j, cid, frame, outdir)
        if frame is not None:  # no dump (a run without --dump): report.md says so
            fig_snapshot(chute, j, cid, frame, outdir)


def mu_of_I(i, mu_s, mu_2, i_0):
    return mu_s + (mu_2 - mu_s) / (1.0 + i_0 / i)


def fit_style(row):
    """Colour and line style of a fit row: DE by k_n, ED black, theory grey."""
    route = int(row["route"])
    if route == ROUTE_DE:
        return kn_colour(row["kn"]), "-"
    return ("k", "--") if route == ROUTE_ED else ("0.5", ":")


def fig_mu_phi_of_I(rheo, fits, outdir, shear=None):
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
                 r"every route $\mu = B_{xy}/B_{yy}$ measured (chutes: their bulk)")
    save(fig, outdir, "fig_mu_phi_of_I.png")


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
        rheo, fits = table(f, "rheology"), table(f, "rheology_fits")
        profiles = table(f, "profiles")
        shear, shear_limits = table(f, "shear"), table(f, "shear_limits")
        ids, source_dir = chute_ids(f, len(chute["theta"]) if chute else 0)
    fig_bagnold(ed, chute, th, outdir, shear)
    fig_gc(ed, outdir)
    fig_coordination(stiff, outdir, chute)
    fig_bagnold_vs_kn(stiff, outdir)
    fig_de_over_ed(stiff, outdir)
    fig_force_ratio(chute, outdir)
    fig_mu_phi_of_I(rheo, fits, outdir, shear)
    fig_profiles_de_ed(chute, profiles, outdir)
    fig_per_chute(chute, profiles, ids, source_dir, outdir)
    helpers = types.SimpleNamespace(plt=plt, save=save, not_measured=not_measured, log_axis=log_axis)
    fig_shear.fig_shear_de_over_ed(shear, shear_limits, outdir, helpers)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
