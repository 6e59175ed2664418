#!/usr/bin/python3
"""analysis/plots/figures.py draws figures a reader can read.

Runs the script's figure functions on a synthetic summary.h5 (every table
filled: five angles, stiffnesses 2e5..2e8, ED and LIGGGHTS points, one error
column left out) and on an empty one, and checks in every figure:
  - every axes has an x and a y label, with units in parentheses;
  - every axes shows at least three labelled ticks on each axis (log axes too);
  - every plotted data series with symbols is an errorbar series with error
    bars (theory and guide lines have no symbols);
  - a figure with data has a legend;
  - a chute series uses its angle's symbol and colour in every figure;
  - the Z vs k_n figure draws the chutes that are not steady as hollow
    symbols, and the B and DE/ED vs k_n figures leave them out;
  - the mu(I), phi(I) figure draws every point of the rheology table and a
    fitted curve only where the fit has numbers;
  - the profile figure has one column per angle with an event-driven chute,
    and in each panel the stiffest steady DE chute's profile and every ED
    chute's of that angle; the Z vs k_n figure draws each ED chute's nu_c t_c.
Usage: figures_test.py FIGURES_PY
"""
import importlib.util
import os
import sys
import tempfile

import h5py
import numpy as np
from matplotlib.container import ErrorbarContainer

spec = importlib.util.spec_from_file_location("figures", sys.argv[1])
figures = importlib.util.module_from_spec(spec)
spec.loader.exec_module(figures)
plt = figures.plt

ANGLES = [21.0, 22.0, 23.0, 24.0, 25.0]
KNS = [2e5, 2e6, 2e7, 2e8]
# Stiff-end rows flagged not steady (as the fig2 study's creeping 21 deg stages).
UNSTEADY = {(21.0, 2e6), (21.0, 2e8), (22.0, 2e6)}
ED_CHUTE_ANGLES = [23.0, 24.0]


def write_table(group, name, rows):
    cols = list(rows[0].keys()) if rows else ["phi"]
    data = np.array([[r[c] for c in cols] for r in rows], dtype=float).reshape(-1, len(cols))
    ds = group.create_dataset(name, data=data)
    ds.attrs["columns"] = ",".join(cols)


def synthetic_summary(path, empty=False):
    ed, chute, stiff, theory, rheo, fits, profiles = [], [], [], [], [], [], []
    if not empty:
        for phi in (0.52, 0.54, 0.56, 0.58):
            b = 20 * np.exp(40 * (phi - 0.52))
            ed.append(dict(phi=phi, n=500, en=0.9, et=0.9, status=0 if phi < 0.575 else 3, T=0.65,
                           Bxx=b, Bxx_err=0.02 * b, Byy=b, Byy_err=0.02 * b, Bzz=0.85 * b, Bzz_err=0.02 * b,
                           Bxy=0.45 * b, Bxy_err=0.01 * b, gc_collision=b, gc_collision_err=0.01 * b,
                           gc_rdf=0.6 * b, gc_rdf_err=0.01 * b, gc_torquato=7.0, Q6=0.02, q6=0.01, overlaps=0))
            for src in (0, 1, 2):
                theory.append(dict(phi=phi, gc=b, source=src, T=0.6, Bxx=1.2 * b, Byy=1.2 * b, Bzz=b, Bxy=0.5 * b))
        for engine in (0, 1):
            for theta in ANGLES:
                for kn in (KNS if engine == 0 else KNS[:1]):
                    phi = 0.76 - 0.008 * theta + 0.002 * np.log10(kn / 2e5)
                    b = 30 * np.exp(40 * (phi - 0.53))
                    z = 2.5 * (2e5 / kn) ** 0.3 * (26 - theta) / 5
                    chute.append(dict(engine=engine, theta=theta, kn=kn, kn_start=kn, status=0, phi=phi,
                                      gammadot=0.3, Bxx=b, Bxx_err=0.03 * b, Byy=b, Byy_err=0.03 * b, Bzz=0.8 * b,
                                      Bzz_err=0.03 * b, Bxy=0.45 * b, Bxy_err=0.01 * b, Z=z, Z_err=0.02 * z,
                                      force_ratio=(0.2 + 0.01 * (25 - theta)) * (2e5 / kn) ** 0.2,
                                      force_ratio_err=0.005,
                                      tan_theta_check=1.0, tan_theta_check_err=0.01, geometry=1))
                    if engine == 0:
                        inside = theta >= 24
                        stiff.append(dict(theta=theta, kn=kn, geometry=1, phi=phi, phi_err=0.001, phi_spread=0.01,
                                          gammadot=0.3, Z=z, Z_err=0.02 * z, t_c=0.005 * (2e5 / kn) ** 0.5,
                                          nu_chute=100, nu_chute_err=2, nu_ed=120, nu_ed_err=3,
                                          Z_binary_chute=0.8 * z, Z_binary_chute_err=0.02 * z,
                                          Z_binary_ed=0.7 * z, Z_binary_ed_err=0.02 * z,
                                          kn_crossover_ed=3e5 if kn == 2e8 else np.nan, Byy=b, Byy_err=0.03 * b,
                                          Bxy=0.45 * b, Bxy_err=0.01 * b,
                                          de_ed_Byy=1.2, de_ed_Byy_err=0.05, de_ed_Bxy=1.2, de_ed_Bxy_err=0.05,
                                          de_ed_slab_Byy=1.3 + 0.1 * (theta - 24) if inside else np.nan,
                                          de_ed_slab_Byy_err=0.05,
                                          de_ed_slab_Bxy=1.2 + 0.1 * (theta - 24) if inside else np.nan,
                                          de_ed_slab_Bxy_err=0.05,
                                          continued=1.0 if kn > 2e5 else 0.0,
                                          believed=0.0 if (theta, kn) in UNSTEADY else 1.0))
        # Event-driven chutes (engine 2) at 23 and 24 deg, TC of 2e8 and 2e10
        # (one not steady), and the slab profiles of them and of every DE chute.
        for theta in ED_CHUTE_ANGLES:
            for kn, status in ((2e8, 0), (2e10, 2)):
                chute.append(dict(engine=2, theta=theta, kn=kn, kn_start=kn, status=status, phi=0.56, gammadot=0.5,
                                  Bxx=70, Bxx_err=2, Byy=70, Byy_err=2, Bzz=60, Bzz_err=2, Bxy=30, Bxy_err=1,
                                  Z=0.03 * (2e8 / kn) ** 0.5, Z_err=0.001, force_ratio=np.nan, force_ratio_err=np.nan,
                                  tan_theta_check=0.97, tan_theta_check_err=0.003, geometry=1))
        for j, row in enumerate(chute):
            for y in np.arange(2.5, 46.0, 1.0):
                profiles.append(dict(chute=j, engine=row["engine"], theta=row["theta"], kn=row["kn"], from_state=0,
                                     geometry=1, believed=1, y=y, phi=0.57 if y < 42 else 0.01,
                                     ux=row["gammadot"] * (y - 2)))
        # mu(I), phi(I): DE per angle and k_n, ED at two sizes, theory; fits
        # for DE 2e5 and ED 500, none (NaN) for DE 2e8 (not enough points).
        for theta in ANGLES:
            for kn in KNS:
                i = 0.02 * (theta - 20) * (1 + 0.05 * np.log10(kn / 2e5))
                rheo.append(dict(route=0, engine=0, theta=theta, kn=kn, n=np.nan, geometry=1,
                                 phi=0.6 - 0.3 * i, phi_err=0.001, I=i, I_err=0.02 * i,
                                 mu=np.tan(np.radians(theta)), mu_err=0.0,
                                 stress_ratio=np.tan(np.radians(theta)), stress_ratio_err=0.003))
        for n in (500, 2048):
            for phi in (0.52, 0.55, 0.57):
                i = (0.6 - phi) / 0.28
                rheo.append(dict(route=1, engine=np.nan, theta=np.nan, kn=np.nan, n=n, geometry=np.nan, phi=phi,
                                 phi_err=0.0, I=i, I_err=0.01 * i, mu=0.38 + 0.3 * i, mu_err=0.005,
                                 stress_ratio=0.38 + 0.3 * i, stress_ratio_err=0.005))
                rheo.append(dict(route=2, engine=np.nan, theta=np.nan, kn=np.nan, n=n, geometry=np.nan, phi=phi,
                                 phi_err=0.0, I=0.9 * i, I_err=0.002, mu=0.445, mu_err=1e-5,
                                 stress_ratio=0.445, stress_ratio_err=1e-5))
        nan = np.nan
        for route, kn, n, ok in ((0, 2e5, nan, True), (0, 2e8, nan, False), (1, nan, 500, True)):
            v = (lambda x: x) if ok else (lambda x: nan)
            fits.append(dict(route=route, engine=0 if route == 0 else nan, kn=kn, n=n, geometry=1, mu_points=5,
                             mu_s=v(0.37), mu_s_err=v(0.01), mu_2=v(0.6), mu_2_err=v(0.05), I_0=v(0.2),
                             I_0_err=v(0.05), mu_I_lo=v(0.02), mu_I_hi=v(0.3), phi_points=5, phi_c=v(0.6),
                             phi_c_err=v(0.001), b=v(0.3), b_err=v(0.01), phi_I_lo=v(0.02), phi_I_hi=v(0.3)))
        # A summary from before an error column existed: the figure draws no bar there.
        for r in ed:
            del r["gc_collision_err"]
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "bagnold-result"
        f.attrs["kind"] = "summary"
        g = f.create_group("series")
        for name, rows in (("ed", ed), ("chute", chute), ("stiffness", stiff), ("theory", theory),
                           ("rheology", rheo), ("rheology_fits", fits), ("profiles", profiles)):
            write_table(g, name, rows)


def _pos(label, axis):
    x, y = label.get_position()
    return x if axis.axis_name == "x" else y


# The synthetic summary leaves out gc_collision_err: that series must draw no
# bar at all (not a zero-length one).
WITHOUT_ERRORS = {"ED, from the collision rate"}


def check_figure(name, fig, has_data, problems):
    fig.canvas.draw()
    axes = [ax for ax in fig.axes if ax.get_visible()]
    legends = list(fig.legends) + [ax.get_legend() for ax in axes if ax.get_legend()]
    if has_data and not legends:
        problems.append(f"{name}: no legend")
    for k, ax in enumerate(axes):
        where = f"{name}, axes {k}"
        for axis, label, lim in ((ax.xaxis, ax.get_xlabel(), ax.get_xlim()),
                                 (ax.yaxis, ax.get_ylabel(), ax.get_ylim())):
            if not label.strip():
                problems.append(f"{where}: no {axis.axis_name} label")
            elif not ("(" in label and ")" in label):
                problems.append(f"{where}: {axis.axis_name} label '{label}' names no unit")
            lo, hi = min(lim), max(lim)
            shown = [t.get_text() for t in axis.get_majorticklabels()
                     if t.get_text().strip() and lo * (1 - 1e-9) - 1e-12 <= _pos(t, axis) <= hi * (1 + 1e-9) + 1e-12]
            if len(shown) < 3:
                problems.append(f"{where}: {axis.axis_name} axis ({axis.get_scale()}) labels only {shown}")
        in_errorbars = {}
        for c in ax.containers:
            if isinstance(c, ErrorbarContainer):
                data_line, caps, bars = c.lines
                in_errorbars[id(data_line)] = c
        for line in ax.lines:
            marker = line.get_marker()
            if marker in (None, "None", "none", "", " ") or len(line.get_xdata()) == 0:
                continue
            if id(line) in in_errorbars:
                c = in_errorbars[id(line)]
                label = c.get_label() or line.get_label()
                finite_bars = sum(seg.size > 0 and np.isfinite(seg).all()
                                  for coll in c.lines[2] for seg in coll.get_segments())
                if not c.has_yerr:
                    problems.append(f"{where}: series '{label}' has no error bars")
                elif label in WITHOUT_ERRORS:
                    if finite_bars:
                        problems.append(f"{where}: series '{label}' has no errors in the file but draws bars")
                elif not finite_bars:
                    problems.append(f"{where}: series '{label}' draws no error bar")
            elif line not in [cap for c in in_errorbars.values() for cap in c.lines[1]]:
                problems.append(f"{where}: series '{line.get_label()}' (marker {marker}) drawn without error bars")
        # One symbol and colour per angle: a series labelled "<theta> deg" uses them.
        for c in in_errorbars.values():
            line = c.lines[0]
            label = c.get_label() or ""
            if label.endswith(" deg"):
                theta = float(label.split()[0])
                if line.get_marker() != figures.angle_marker(theta):
                    problems.append(f"{where}: {label} drawn with marker {line.get_marker()}")
                if line.get_color() != figures.angle_colour(theta):
                    problems.append(f"{where}: {label} drawn in {line.get_color()}")


def hollow_points(fig):
    """(theta, k_n) of every chute point drawn with a white face."""
    out = set()
    for ax in fig.axes:
        for c in ax.containers:
            if isinstance(c, ErrorbarContainer) and c.lines[0].get_markerfacecolor() in ("white", "w", (1, 1, 1, 1)):
                theta = float((c.get_label() or "nan").split()[0])
                out |= {(theta, float(k)) for k in c.lines[0].get_xdata()}
    return out


def points_at(fig):
    """How many chute points each axes draws in all: the B and DE/ED figures
    must not count the unsteady ones."""
    return [sum(len(c.lines[0].get_xdata()) for c in ax.containers if isinstance(c, ErrorbarContainer))
            for ax in fig.axes]


def check_unsteady(name, fig, has_data, problems):
    if not has_data:
        return
    hollow = hollow_points(fig)
    if name == "fig_coordination_vs_kn.png":
        # Z from the chute plus the two binary estimates are drawn for steady rows only.
        if hollow != UNSTEADY:
            problems.append(f"{name}: hollow points {sorted(hollow)}, expected the unsteady rows {sorted(UNSTEADY)}")
    elif name in ("fig_bagnold_vs_kn.png", "fig_de_over_ed_vs_kn.png"):
        if hollow:
            problems.append(f"{name}: draws unsteady rows {sorted(hollow)}")
        if name == "fig_bagnold_vs_kn.png":
            expected = len(ANGLES) * len(KNS) - len(UNSTEADY)
            for k, n in enumerate(points_at(fig)):
                if n != expected:
                    problems.append(f"{name}, axes {k}: {n} points, expected the {expected} steady rows")


def check_rheology(name, fig, has_data, problems):
    """Every rheology point drawn in each panel (20 DE + 6 ED + 6 theory), and
    one fitted curve per fit with numbers (two of the three)."""
    if name != "fig_mu_phi_of_I.png" or not has_data:
        return
    for k, ax in enumerate(fig.axes):
        points = sum(len(c.lines[0].get_xdata()) for c in ax.containers if isinstance(c, ErrorbarContainer))
        if points != 32:
            problems.append(f"{name}, axes {k}: {points} points, expected 32")
        curves = [ln for ln in ax.lines if ln.get_marker() in (None, "None", "none", "", " ") and len(ln.get_xdata()) == 100]
        if len(curves) != 2:
            problems.append(f"{name}, axes {k}: {len(curves)} fitted curves, expected 2")


def check_profiles(name, fig, has_data, problems):
    """One column per ED angle; each panel: the DE chute at 2e8 and the two ED chutes."""
    if name == "fig_coordination_vs_kn.png" and has_data:
        stars = sum(len(c.lines[0].get_xdata()) for ax in fig.axes for c in ax.containers
                    if isinstance(c, ErrorbarContainer) and c.lines[0].get_marker() == figures.ED_MARKER)
        if stars != 2 * len(ED_CHUTE_ANGLES):
            problems.append(f"{name}: {stars} ED chute points, expected {2 * len(ED_CHUTE_ANGLES)}")
    if name != "fig_profiles_de_ed.png" or not has_data:
        return
    if len(fig.axes) != 2 * len(ED_CHUTE_ANGLES):
        problems.append(f"{name}: {len(fig.axes)} panels, expected {2 * len(ED_CHUTE_ANGLES)}")
    for ax in fig.axes:
        labels = [ln.get_label() for ln in ax.lines]
        if len(labels) != 3 or not any(lb.startswith("DE") for lb in labels) or sum(lb.startswith("ED") for lb in labels) != 2:
            problems.append(f"{name}: panel '{ax.get_title()}' draws {labels}")
        if not any("not steady" in lb for lb in labels):
            problems.append(f"{name}: panel '{ax.get_title()}' does not mark the unsteady ED chute")


def run(summary, outdir, has_data):
    problems = []
    drawn = []

    def capture(fig, _outdir, name):
        check_figure(name, fig, has_data, problems)
        check_unsteady(name, fig, has_data, problems)
        check_rheology(name, fig, has_data, problems)
        check_profiles(name, fig, has_data, problems)
        drawn.append(name)
        plt.close(fig)

    figures.save = capture
    rc = figures.main(["figures.py", summary, outdir])
    assert rc == 0, rc
    assert len(drawn) == 8, drawn
    return drawn, problems


def main():
    work = tempfile.mkdtemp()
    failures = []
    for empty in (False, True):
        path = os.path.join(work, f"summary_{'empty' if empty else 'full'}.h5")
        synthetic_summary(path, empty)
        drawn, problems = run(path, work, has_data=not empty)
        print(f"{'empty' if empty else 'full'} summary: {len(drawn)} figures, {len(problems)} problems")
        failures += problems
    for p in failures:
        print("FAIL", p)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
