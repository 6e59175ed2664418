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
    chute's of that angle; the Z vs k_n figure draws each ED chute's nu_c t_c;
  - every steady chute with a profile (and no other) gets fig_profile_<id>
    (a file from a folder beside the study's, ../apart/c1, as apart_c1),
    and the one with a dump fig_snapshot_<id>; on chute 0, whose profile is an exact Bagnold profile
    with sigma_yy equal to the weight above and whose dump is a simple cubic
    lattice of spacing 0.98 d (6 overlapping neighbours inside, 5 at the
    surface): the fit curve is the profile's u_0 + A [H^3/2 - (H - h)^3/2],
    the weight curve is rho_p g cos(theta) [0.57 (42 - y) + 0.01 * 4] (the
    closed-form integral of the synthetic phi), Z(y) is 6 below the top
    layer and 5 in it, and the snapshot draws every sphere of the dump.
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


BAGNOLD_U0, BAGNOLD_A = 0.4, 0.02
LATTICE = (6, 8, 5, 0.98)  # nx, ny (one base layer + 7 flowing), nz, spacing (d)


def profiled(j, row):
    """The chutes with a profile: chute 0, the DE chutes at 2e8 of the ED
    angles (fig_profiles_de_ed) and the ED chutes; the others have none (a
    result written before profiles were kept), so no profile figure."""
    return j == 0 or row["engine"] == 2 or (row["engine"] == 0 and row["kn"] == 2e8 and row["theta"] in ED_CHUTE_ANGLES)


def weight_above(y, theta):
    """rho_p g cos(theta) times the synthetic phi (0.57 up to y = 42, 0.01 to
    46) integrated from y to the top, in closed form."""
    rho = 6 / np.pi
    cos = np.cos(np.radians(theta))
    return rho * cos * (0.57 * (42 - y) + 0.01 * 4) if y < 42 else rho * cos * 0.01 * (46 - y)


def write_lattice_dump(path):
    """Two frames of a simple cubic lattice in LAMMPS dump custom format: the
    bottom layer type 2 (the base), u_x = the layer's height."""
    nx, ny, nz, a = LATTICE
    with open(path, "w") as out:
        for frame in range(2):
            out.write(f"ITEM: TIME\n{frame * 20.0}\nITEM: TIMESTEP\n{frame}\nITEM: NUMBER OF ATOMS\n{nx * ny * nz}\n")
            out.write(f"ITEM: BOX BOUNDS pp fm pp\n0 {nx * a}\n0 {ny * a + 3}\n0 {nz * a}\n")
            out.write("ITEM: ATOMS id type x y z vx vy vz radius\n")
            k = 0
            for j in range(ny):
                for i in range(nx):
                    for m in range(nz):
                        k += 1
                        y = 2.5 + j * a
                        out.write(f"{k} {2 if j == 0 else 1} {i * a} {y} {m * a} {y if j else 0} 0 0 0.5 \n")


def write_table(group, name, rows):
    cols = list(rows[0].keys()) if rows else ["phi"]
    data = np.array([[r[c] for c in cols] for r in rows], dtype=float).reshape(-1, len(cols))
    ds = group.create_dataset(name, data=data)
    ds.attrs["columns"] = ",".join(cols)


def synthetic_summary(path, empty=False):
    ed, chute, stiff, theory, rheo, fits, profiles = [], [], [], [], [], [], []
    shear, shear_limits, local = [], [], []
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
            if not profiled(j, row):
                continue
            for y in np.arange(2.5, 46.0, 1.0):
                # An exact Bagnold profile (base 2, surface 42) and sigma_yy = the weight above.
                ux = BAGNOLD_U0 + BAGNOLD_A * (40 ** 1.5 - max(42 - y, 0) ** 1.5)
                pyy = weight_above(y, row["theta"])
                profiles.append(dict(chute=j, engine=row["engine"], theta=row["theta"], kn=row["kn"], from_state=0,
                                     geometry=1, believed=1, y=y, phi=0.57 if y < 42 else 0.01, ux=ux,
                                     gammadot=row["gammadot"], T=0.1, Pyy=pyy,
                                     Pxy=np.tan(np.radians(row["theta"])) * pyy, surface=42.0, bulk_lo=12.0,
                                     bulk_hi=32.0))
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
        # The local rheology: four bulk slabs of the 24 deg chute at 2e8, drawn as dots beside the bulk points.
        for k in range(4):
            i = 0.09 + 0.01 * k
            local.append(dict(route=0, engine=0, theta=24, kn=2e8, n=np.nan, geometry=1, phi=0.6 - 0.3 * i,
                              phi_err=0.002, I=i, I_err=0.01 * i, mu=0.445 + 0.002 * k, mu_err=0.006,
                              stress_ratio=0.445 + 0.002 * k, stress_ratio_err=0.006))
        nan = np.nan
        for route, kn, n, ok in ((0, 2e5, nan, True), (0, 2e8, nan, False), (1, nan, 500, True)):
            v = (lambda x: x) if ok else (lambda x: nan)
            fits.append(dict(route=route, engine=0 if route == 0 else nan, kn=kn, n=n, geometry=1, mu_points=5,
                             mu_s=v(0.37), mu_s_err=v(0.01), mu_2=v(0.6), mu_2_err=v(0.05), I_0=v(0.2),
                             I_0_err=v(0.05), mu_I_lo=v(0.02), mu_I_hi=v(0.3), phi_points=5, phi_c=v(0.6),
                             phi_c_err=v(0.001), b=v(0.3), b_err=v(0.01), phi_I_lo=v(0.02), phi_I_hi=v(0.3)))
        # Homogeneous shear: two phi x four stiffnesses, the softest with enduring contacts, and their limits.
        for phi in (0.55, 0.57):
            for tc in (2e-3, 6.3e-4, 2e-4, 6.3e-5):
                r = 1 + 60 * tc
                shear.append(dict(phi=phi, n=500, tc_gd=tc, kn_chute=1e7, status=0, T=0.6, T_err=0.01, Byy=50 * r,
                                  Byy_err=1, Bzz=42 * r, Bzz_err=1, Bxy=22 * r, Bxy_err=0.5, mu=0.45, mu_err=0.003, Z=300 * tc, Z_err=0.01,
                                  binary=0.0 if tc > 1e-3 else 1.0, r_Byy=r, r_Byy_err=0.02, r_Bxy=r, r_Bxy_err=0.02,
                                  r_mu=1.0, r_mu_err=0.01, r_T=1 - 50 * tc, r_T_err=0.01, phi_offset=0.0,
                                  phi_offset_err=0.001))
            shear_limits.append(dict(phi=phi, points=3, Byy0=1.0, Byy0_err=0.01, Byy_slope=60, Bxy0=1.0,
                                     Bxy0_err=0.01, Bxy_slope=60, mu0=1.0, mu0_err=0.01, mu_slope=0.0, T0=1.0,
                                     T0_err=0.01, T_slope=-50))
        # A summary from before an error column existed: the figure draws no bar there.
        for r in ed:
            del r["gc_collision_err"]
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "bagnold-result"
        f.attrs["kind"] = "summary"
        g = f.create_group("series")
        for name, rows in (("ed", ed), ("chute", chute), ("stiffness", stiff), ("theory", theory),
                           ("rheology", rheo), ("local_rheology", local), ("rheology_fits", fits), ("profiles", profiles),
                           ("shear", shear), ("shear_limits", shear_limits)):
            write_table(g, name, rows)
        p = f.create_group("parameters")
        # Odd rows as files of a folder beside the study's (bagnold report --with): named by their relative path.
        p.attrs["chute_files"] = "".join(f"{'../apart/' if j % 2 else ''}c{j}.h5\n" for j in range(len(chute)))
        p.attrs["source_dir"] = os.path.dirname(path)
    if not empty:
        write_lattice_dump(os.path.join(os.path.dirname(path), "c0.dump"))


def _pos(label, axis):
    x, y = label.get_position()
    return x if axis.axis_name == "x" else y


# The synthetic summary leaves out gc_collision_err: that series must draw no
# bar at all (not a zero-length one).
WITHOUT_ERRORS = {"ED, from the collision rate"}


def check_figure(name, fig, has_data, problems):
    fig.canvas.draw()
    # A colour bar is a key, not a data axes: it needs a label with a unit only.
    bars = [ax for ax in fig.axes if hasattr(ax, "_colorbar")]
    for ax in bars:
        label = ax.get_ylabel() or ax.get_xlabel()
        if not ("(" in label and ")" in label):
            problems.append(f"{name}: colour bar label '{label}' names no unit")
    axes = [ax for ax in fig.axes if ax.get_visible() and ax not in bars]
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
    """Every rheology point drawn in each panel (20 DE + 6 ED + 6 theory + 8 DE
    in homogeneous shear + 4 chute slabs of the local rheology), the slabs in
    the legend, and one fitted curve per fit with numbers (two of the three)."""
    if name != "fig_mu_phi_of_I.png" or not has_data:
        return
    for k, ax in enumerate(fig.axes):
        points = sum(len(c.lines[0].get_xdata()) for c in ax.containers if isinstance(c, ErrorbarContainer))
        if points != 44:
            problems.append(f"{name}, axes {k}: {points} points, expected 44")
        curves = [ln for ln in ax.lines if ln.get_marker() in (None, "None", "none", "", " ") and len(ln.get_xdata()) == 100]
        if len(curves) != 2:
            problems.append(f"{name}, axes {k}: {len(curves)} fitted curves, expected 2")
    labels = [t.get_text() for lg in fig.legends for t in lg.get_texts()]
    if not any("slab by slab" in t for t in labels):
        problems.append(f"{name}: no legend entry for the chute slabs, legend {labels}")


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


def per_chute_name(name):
    return name.startswith("fig_profile_") or name.startswith("fig_snapshot_")


def check_chute0(name, fig, problems):
    """The profile and snapshot of chute 0 (21 deg; see the module docstring)."""
    from matplotlib.collections import EllipseCollection
    if name == "fig_profile_c0.png":
        ax_u, ax_z, ax_s = fig.axes[1], fig.axes[3], fig.axes[4]
        fit = [ln for ln in ax_u.lines if ln.get_label().startswith("Bagnold fit")]
        if len(fit) != 1:
            problems.append(f"{name}: {len(fit)} Bagnold fit curves")
        else:
            u, y = fit[0].get_xdata(), fit[0].get_ydata()
            truth = BAGNOLD_U0 + BAGNOLD_A * (40 ** 1.5 - np.clip(42 - y, 0, None) ** 1.5)
            if not np.allclose(u, truth, rtol=1e-6, atol=1e-9):
                problems.append(f"{name}: fit curve off the exact profile by {np.max(np.abs(u - truth)):.3g}")
        weight = [ln for ln in ax_s.lines if ln.get_label().startswith("weight")]
        if len(weight) != 1:
            problems.append(f"{name}: {len(weight)} weight curves")
        else:
            w, y = weight[0].get_xdata(), weight[0].get_ydata()
            truth = np.array([weight_above(v, 21.0) for v in y])
            if not np.allclose(w, truth, rtol=1e-9):
                problems.append(f"{name}: weight above off the closed form by {np.max(np.abs(w - truth)):.3g}")
        zl = [ln for ln in ax_z.lines if ln.get_label() == "last dump frame"]
        nx, ny, nz, a = LATTICE
        if len(zl) != 1:
            problems.append(f"{name}: no Z(y) from the dump")
        else:
            z, y = zl[0].get_xdata(), zl[0].get_ydata()
            layers = 2.5 + a * np.arange(1, ny)
            got = [float(z[np.argmin(np.abs(y - v))]) for v in layers]
            want = [6.0] * (ny - 2) + [5.0]
            if not np.allclose(got, want):
                problems.append(f"{name}: Z per lattice layer {got}, expected {want}")
    if name == "fig_snapshot_c0.png":
        colls = [c for c in fig.axes[0].collections if isinstance(c, EllipseCollection)]
        nx, ny, nz, _ = LATTICE
        n = sorted(len(c.get_offsets()) for c in colls)
        if n != sorted([nx * nz, nx * (ny - 1) * nz]):
            problems.append(f"{name}: circles per collection {n}, expected {nx * nz} base and {nx * (ny - 1) * nz} flowing")


def run(summary, outdir, has_data):
    problems = []
    drawn = []

    def capture(fig, _outdir, name):
        check_figure(name, fig, has_data, problems)
        check_unsteady(name, fig, has_data, problems)
        check_rheology(name, fig, has_data, problems)
        check_profiles(name, fig, has_data, problems)
        check_chute0(name, fig, problems)
        drawn.append(name)
        plt.close(fig)

    figures.fig_common.on_save = capture
    rc = figures.main(["figures.py", summary, outdir])
    assert rc == 0, rc
    study = [d for d in drawn if not per_chute_name(d)]
    assert len(study) == 9, study
    # Steady: every DE and LIGGGHTS row (status 0) and the ED rows at 2e8, not those at 2e10 (status 2);
    # drawn: the steady ones with a profile (chute 0, DE 2e8 at 23 and 24 deg, ED 2e8 at 23 and 24 deg).
    n_de = len(ANGLES) * (len(KNS) + 1)
    de_2e8 = [ANGLES.index(t) * len(KNS) + KNS.index(2e8) for t in ED_CHUTE_ANGLES]
    steady = [0] + de_2e8 + [n_de + 2 * k for k in range(len(ED_CHUTE_ANGLES))] if has_data else []
    # A snapshot only where there is a dump: chute 0's.
    want = sorted([f"fig_profile_{'apart_' if j % 2 else ''}c{j}.png" for j in steady]
                  + (["fig_snapshot_c0.png"] if has_data else []))
    got = sorted(d for d in drawn if per_chute_name(d))
    if got != want:
        problems.append(f"per-chute figures {got}, expected {want}")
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
    # Figure names: a file of a folder beside the study's (../steady/x) and
    # one of the study itself whose flattened names meet get two figures.
    ids = sys.modules["fig_chute"].figure_ids(["../steady/x", "steady_x", "y", "./y", "z"])
    if ids != ["steady_x", "steady_x_1", "y", "y_3", "z"]:
        failures.append(f"figure_ids gave {ids}")
    # A suffixed name that meets another id's own name takes the next free suffix.
    ids = sys.modules["fig_chute"].figure_ids(["x_2", "x", "x"])
    if ids != ["x_2", "x", "x_3"]:
        failures.append(f"figure_ids gave {ids} (a suffix met a name)")
    for p in failures:
        print("FAIL", p)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
