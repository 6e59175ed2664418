#!/usr/bin/python3
"""Read bagnold's HDF5 files with h5py and numpy (docs/python.md).

Usage: read_results.py RESULT_H5 [SUMMARY_H5 [FIGURE_PNG]]
  RESULT_H5   one run (bagnold ed/chute --out FILE.h5)
  SUMMARY_H5  a study's summary (bagnold report DIR writes DIR/summary.h5)
  FIGURE_PNG  also draw B_xy against phi from the summary's ED table
"""
import sys

import h5py
import numpy as np


def text(value):
    """HDF5 strings come back as bytes."""
    return value.decode() if isinstance(value, bytes) else value


def columns_of(dataset):
    """A table's column names ([] for a plain array)."""
    return text(dataset.attrs["columns"]).split(",") if "columns" in dataset.attrs else []


def as_table(data, columns):
    """A 2-D array with named columns as {column: 1-D array}."""
    data = np.asarray(data, dtype=float).reshape(-1, len(columns))
    return {c: data[:, i] for i, c in enumerate(columns)}


def read_result(path):
    """One run: kind and status, its parameters (inputs), its summary (results;
    the error bar of key K is K_err) and its series (numpy arrays)."""
    with h5py.File(path, "r") as f:
        return {
            "kind": text(f.attrs["kind"]),
            "status": text(f.attrs["status"]),
            "parameters": {k: text(v) for k, v in f["parameters"].attrs.items()},
            "summary": {k: text(v) for k, v in f["summary"].attrs.items()},
            "series": {k: ds[()] for k, ds in f["series"].items()},
            "columns": {k: columns_of(ds) for k, ds in f["series"].items()},
        }


def read_summary(path):
    """summary.h5 as {table: {column: 1-D array}}, one row per run; tables ed,
    chute, stiffness and theory (docs/formats.md)."""
    with h5py.File(path, "r") as f:
        return {name: as_table(ds[()], columns_of(ds)) for name, ds in f["series"].items()}


def show_result(path):
    run = read_result(path)
    p, s = run["parameters"], run["summary"]
    print(f"{path.split('/')[-1]}: kind {run['kind']}, status {run['status']}")
    print("parameters:", ", ".join(f"{k} = {v}" for k, v in p.items()))
    with_errors = [k for k in s if k + "_err" in s]
    print(f"{len(with_errors)} results with error bars, e.g.")
    for k in ("Bxx", "Byy", "Bzz", "Bxy"):
        print(f"  {k} = {s[k]:.6g} +- {s[k + '_err']:.6g}")
    for name, data in run["series"].items():
        cols = run["columns"][name]
        print(f"series {name}: {data.shape}" + (f" columns {','.join(cols)}" if cols else ""))
    if "profile" in run["series"]:  # a chute: B_xy slab by slab, bulk only
        prof = as_table(run["series"]["profile"], run["columns"]["profile"])
        bulk = (prof["y"] > s["bulk_lo"]) & (prof["y"] < s["bulk_hi"])
        print(f"profile: {bulk.sum()} bulk slabs, B_xy from {prof['Bxy'][bulk].min():.4g} "
              f"to {prof['Bxy'][bulk].max():.4g}")


def show_summary(path):
    tables = read_summary(path)
    for name, t in tables.items():
        print(f"table {name}: {len(next(iter(t.values())))} rows, {len(t)} columns")
    ed = tables["ed"]
    print("   phi     N          B_xy             g_c (collisions)")
    for i in np.argsort(ed["phi"]):
        print(f"{ed['phi'][i]:6.3f} {ed['n'][i]:5.0f}  {ed['Bxy'][i]:8.4f} +- {ed['Bxy_err'][i]:.4f}"
              f"  {ed['gc_collision'][i]:8.4f} +- {ed['gc_collision_err'][i]:.4f}")
    return tables


def plot_bxy(tables, png):
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt

    ed = tables["ed"]
    plt.errorbar(ed["phi"], ed["Bxy"], yerr=ed["Bxy_err"], fmt="o")
    plt.xlabel("volume fraction phi")
    plt.ylabel("B_xy (m/d)")
    plt.savefig(png)
    print(f"wrote {png}")


if __name__ == "__main__":
    if not 2 <= len(sys.argv) <= 4:
        sys.exit(__doc__)
    show_result(sys.argv[1])
    if len(sys.argv) >= 3:
        tables = show_summary(sys.argv[2])
        if len(sys.argv) == 4:
            plot_bxy(tables, sys.argv[3])
