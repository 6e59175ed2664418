"""The homogeneous-shear figure family: soft against hard spheres at equal
phi (summary.h5 tables `shear` and `shear_limits`, written by bagnold report
from the shear ruler). Drawn with the helpers of figures.py."""
import numpy as np

QUANTITIES = [("r_Byy", "Byy", r"$B_{yy}$"), ("r_Bxy", "Bxy", r"$B_{xy}$"), ("r_mu", "mu", r"$\mu$"),
              ("r_T", "T", r"$T/\dot\gamma^2 d^2$")]


def fig_shear_de_over_ed(shear, limits, outdir, h):
    """DE/ED of B_yy, B_xy, mu and T against t_c gammadot, one colour per phi,
    with each phi's linear fit to the hard limit and its intercept at the
    left edge. h: figures.py's helpers (plt, save, not_measured, log_axis)."""
    fig, axes = h.plt.subplots(1, 4, figsize=(17, 4.4), constrained_layout=True)
    phis = sorted(set(shear["phi"])) if shear else []
    cmap = h.plt.get_cmap("viridis")
    colour = {phi: cmap(i / max(1, len(phis) - 1)) for i, phi in enumerate(phis)}
    x_left = 5e-6
    for ax, (key, lim, label) in zip(axes, QUANTITIES):
        for phi in phis:
            sel = (shear["phi"] == phi) & np.isfinite(shear[key])
            if not np.any(sel):
                continue
            order = np.argsort(shear["tc_gd"][sel])
            x, y, e = shear["tc_gd"][sel][order], shear[key][sel][order], shear[key + "_err"][sel][order]
            binary = shear["binary"][sel][order] > 0.5
            ax.errorbar(x[binary], y[binary], yerr=e[binary], fmt="o", color=colour[phi], ms=5, capsize=2,
                        label=f"$\\phi$ = {phi:g}")
            ax.errorbar(x[~binary], y[~binary], yerr=e[~binary], fmt="o", mfc="none", color=colour[phi], ms=5,
                        capsize=2)
            if limits:
                row = np.nonzero(limits["phi"] == phi)[0]
                if row.size and np.isfinite(limits[lim + "0"][row[0]]):
                    a, b, ae = limits[lim + "0"][row[0]], limits[lim + "_slope"][row[0]], limits[lim + "0_err"][row[0]]
                    grid = np.geomspace(x_left, 1e-3, 50)
                    ax.plot(grid, a + b * grid, "-", color=colour[phi], lw=1)
                    ax.errorbar([x_left * 1.3], [a], yerr=[ae], fmt="s", color=colour[phi], ms=6, capsize=3)
        ax.axhline(1.0, color="k", lw=0.8, ls=":")
        ax.set_xscale("log")
        ax.set_xlim(x_left, 1e-2)
        if not ax.has_data():
            h.not_measured(ax, "no DE shear run beside an ED state")
        h.log_axis(ax, "x")
        ax.set_xlabel(r"stiffness $t_c \dot\gamma$ (dimensionless)")
        ax.set_ylabel(f"DE/ED ratio of {label} (dimensionless)")
        ax.grid(alpha=0.3, which="both")
    if phis:
        axes[0].legend(fontsize=8, title="filled: binary contacts", title_fontsize=8)
    fig.suptitle(r"Homogeneous shear at equal $\phi$: soft (DE) over hard (ED) spheres against $t_c\dot\gamma$; "
                 r"lines: linear fits ($t_c\dot\gamma \leq 10^{-3}$), squares: their $k_n\to\infty$ intercepts")
    h.save(fig, outdir, "fig_shear_de_over_ed.png")
