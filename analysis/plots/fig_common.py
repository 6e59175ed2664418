"""What every figure family shares: one symbol and colour per angle, the
axes' helpers, reading summary.h5 tables, saving a figure atomically."""
import os
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, LogLocator, NullFormatter  # noqa: E402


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
    # Stiffer than 2e8 (an ED chute's TC stiffness, 2e10-2e12) gets the scale's
    # end colour, apart from 2e8's.
    x = (np.log10(kn) - np.log10(2e5)) / 3.0
    if x > 1.0 + 1e-9:
        return plt.cm.viridis(1.0)
    return plt.cm.viridis(0.85 * max(x, 0.0))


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


# A test sets this to receive each figure instead of its file (tests/analysis/figures_test.py).
on_save = None


def save(fig, outdir, name):
    if on_save is not None:
        return on_save(fig, outdir, name)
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


ROUTE_DE, ROUTE_ED, ROUTE_THEORY = 0, 1, 2
I_LABEL = r"inertial number $I = \dot\gamma d/\sqrt{P/\rho_p}$ (dimensionless)"


def ed_tc_colour(kn):
    """One colour per TC duration of an event-driven chute (its k_n): they
    are not DE stiffnesses, so not on the DE colour scale."""
    if kn <= 0:
        return "tab:gray"
    return {2e8: "tab:green", 2e10: "tab:blue"}.get(float(kn), "tab:brown")


RHO_P = 6.0 / np.pi  # particle density, m / (pi d^3 / 6)
