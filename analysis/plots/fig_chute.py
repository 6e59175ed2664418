"""The chutes one by one: profiles of DE beside ED per angle, each steady chute's profiles and its snapshot from the dump."""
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


def figure_id(cid):
    """A chute id as part of a figure's file name: a file from a folder beside
    the study's (bagnold report --with) is named by its path relative to it,
    e.g. ../steady/de_x, and becomes steady_de_x."""
    parts = [p for p in cid.replace("\\", "/").split("/") if p not in ("", ".", "..")]
    return "_".join(parts)


def figure_ids(ids):
    """figure_id of every chute id, none twice: where flattening makes two ids
    one (../steady/de_x beside a file steady_de_x.h5 of the study itself),
    each but the first of them is followed by _<row> (or the first free
    _<n> after it) so that no figure overwrites another's."""
    out, seen = [], set()
    for k, cid in enumerate(ids):
        base = fid = figure_id(cid)
        n = k
        while fid in seen:
            fid = f"{base}_{n}"
            n += 1
        seen.add(fid)
        out.append(fid)
    return out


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


def fig_profile(chute, profiles, j, cid, fid, frame, outdir):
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
        save(fig, outdir, f"fig_profile_{fid}.png")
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
    save(fig, outdir, f"fig_profile_{fid}.png")


def fig_snapshot(chute, j, cid, fid, frame, outdir):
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
    save(fig, outdir, f"fig_snapshot_{fid}.png")


def fig_per_chute(chute, profiles, ids, source_dir, outdir):
    have = set(int(c) for c in profiles["chute"]) if profiles else set()
    fids = figure_ids(ids)
    for j in steady_rows(chute):
        if j not in have:
            continue  # a result without a profile (written before profiles were kept)
        cid = ids[j]
        dump = os.path.join(source_dir or outdir, cid + ".dump")
        frame = last_frame(dump)
        fig_profile(chute, profiles, j, cid, fids[j], frame, outdir)
        if frame is not None:  # no dump (a run without --dump): report.md says so
            fig_snapshot(chute, j, cid, fids[j], frame, outdir)
