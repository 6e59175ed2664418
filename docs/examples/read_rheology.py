#!/usr/bin/python3
"""mu(I) and phi(I) from a study's summary.h5 (docs/python.md).

Usage: read_rheology.py SUMMARY_H5
  SUMMARY_H5  bagnold report DIR writes DIR/summary.h5

Prints every point of the table `rheology` (one per steady chute, ED state
and theory point) grouped by route, and the fits of `rheology_fits`,
mu(I) = mu_s + (mu_2 - mu_s) / (1 + I_0 / I) and phi(I) = phi_c - b I,
evaluated at each point (docs/formats.md has the columns).
"""
import sys

import h5py
import numpy as np

ROUTES = {0: "DE", 1: "ED", 2: "theory"}
ENGINES = {0: "LAMMPS", 1: "LIGGGHTS"}


def table(f, name):
    """A summary table as {column: 1-D array}."""
    ds = f["series"][name]
    cols = ds.attrs["columns"]
    cols = (cols.decode() if isinstance(cols, bytes) else cols).split(",")
    data = np.asarray(ds[()], dtype=float).reshape(-1, len(cols))
    return {c: data[:, i] for i, c in enumerate(cols)}


def label(t, i):
    """Which curve a row belongs to: DE per engine and k_n, ED and theory per N."""
    route = ROUTES[int(t["route"][i])]
    if route == "DE" and int(t["engine"][i]) == 2:  # the event-driven chute: k_n of its TC duration
        return f"ED chute, TC of k_n = {t['kn'][i]:.0e}"
    if route == "DE":
        return f"DE {ENGINES[int(t['engine'][i])]} k_n = {t['kn'][i]:.0e}"
    return f"{route} N = {t['n'][i]:.0f}"


def mu_of_I(fit, i, I):
    return fit["mu_s"][i] + (fit["mu_2"][i] - fit["mu_s"][i]) / (1 + fit["I_0"][i] / I)


def main(path):
    with h5py.File(path, "r") as f:
        pts, fits = table(f, "rheology"), table(f, "rheology_fits")
    fit_of = {label(fits, i): i for i in range(len(fits["route"]))}
    for name in sorted({label(pts, i) for i in range(len(pts["route"]))}):
        rows = [i for i in range(len(pts["route"])) if label(pts, i) == name]
        rows.sort(key=lambda i: pts["I"][i])
        k = fit_of.get(name)
        print(f"{name}: {len(rows)} points")
        if k is not None and np.isfinite(fits["mu_s"][k]):
            print(f"  mu(I) fit: mu_s = {fits['mu_s'][k]:.4f} +- {fits['mu_s_err'][k]:.4f}, "
                  f"mu_2 = {fits['mu_2'][k]:.3f} +- {fits['mu_2_err'][k]:.3f}, "
                  f"I_0 = {fits['I_0'][k]:.3f} +- {fits['I_0_err'][k]:.3f}")
        else:
            print("  mu(I) fit: none")
        if k is not None and np.isfinite(fits["phi_c"][k]):
            print(f"  phi(I) fit: phi_c = {fits['phi_c'][k]:.4f} +- {fits['phi_c_err'][k]:.4f}, "
                  f"b = {fits['b'][k]:.3f} +- {fits['b_err'][k]:.3f}")
        print("        I             mu        mu fit      phi       phi fit")
        for i in rows:
            has_mu = k is not None and np.isfinite(fits["mu_s"][k])
            has_phi = k is not None and np.isfinite(fits["phi_c"][k])
            mu_fit = f"{mu_of_I(fits, k, pts['I'][i]):8.4f}" if has_mu else "       —"
            phi_fit = f"{fits['phi_c'][k] - fits['b'][k] * pts['I'][i]:8.4f}" if has_phi else "       —"
            print(f"  {pts['I'][i]:.4f} +- {pts['I_err'][i]:.4f}  {pts['mu'][i]:.4f}  {mu_fit}  "
                  f"{pts['phi'][i]:.4f}  {phi_fit}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
