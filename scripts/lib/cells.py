"""Reading holdfast's cell snapshots (cells.NNNN.csv) and sampling them."""
import csv
import glob
import os

import numpy as np


def load(path):
    """Returns (time, dict of column name -> numpy array)."""
    with open(path) as f:
        first = f.readline()
        time = float(first.split("=")[1].split()[0]) if first.startswith("#") else 0.0
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return time, {n: data[:, i] for i, n in enumerate(names)}


def snapshots(directory):
    return sorted(glob.glob(os.path.join(directory, "cells.*.csv")))


def last(directory):
    files = snapshots(directory)
    if not files:
        raise SystemExit(f"no snapshots in {directory}")
    return load(files[-1])


def line_x(cells, field, x0, coords):
    """Field along the vertical line x = x0 at heights coords, interpolating linearly in x
    between the two cell columns that bracket x0, then in y."""
    return _line(cells, field, "x", "y", x0, coords)


def line_y(cells, field, y0, coords):
    return _line(cells, field, "y", "x", y0, coords)


def _line(cells, field, across, along, c0, coords):
    xs = np.unique(np.round(cells[across], 12))
    lo = xs[xs <= c0].max() if (xs <= c0).any() else xs.min()
    hi = xs[xs >= c0].min() if (xs >= c0).any() else xs.max()
    w = 0.0 if hi == lo else (c0 - lo) / (hi - lo)
    out = np.zeros(len(coords))
    for weight, col in ((1 - w, lo), (w, hi)):
        sel = np.isclose(cells[across], col)
        order = np.argsort(cells[along][sel])
        out += weight * np.interp(coords, cells[along][sel][order], cells[field][sel][order])
    return out


def column_heights(cells, field="soil"):
    """Height of a phase per cell column of a structured 2D mesh, h(x) = sum of field * volume / dx:
    the free surface as the thesis draws it, without choosing a contour level. Returns (x, h)."""
    xs = np.round(cells["x"], 10)
    cols = np.unique(xs)
    dx = np.median(np.diff(cols))
    return cols, np.array([np.sum(cells[field][xs == xc] * cells["volume"][xs == xc]) / dx for xc in cols])
