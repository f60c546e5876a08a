#!/usr/bin/python3
"""Compare a lid-driven cavity run with Ghia et al. (1982); prints the max deviations.
usage: cavity_compare.py OUTPUT_DIR [--png FILE]"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "lib"))
import cells as cellsio  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--png")
ap.add_argument("--reference", default=os.path.join(os.path.dirname(__file__), "..", "cases", "cavity", "ghia-re100.csv"))
a = ap.parse_args()
ref = np.genfromtxt(a.reference, delimiter=",", skip_header=2, names=True)
t, c = cellsio.last(a.out)
# interior points only: the end points are boundary values
yi, xi = ref["y"][1:-1], ref["x"][1:-1]
u = cellsio.line_x(c, "velocity_x", 0.5, yi)
v = cellsio.line_y(c, "velocity_y", 0.5, xi)
du = np.abs(u - ref["u"][1:-1]).max()
dv = np.abs(v - ref["v"][1:-1]).max()
print(f"max_deviation_u {du:.5f}")
print(f"max_deviation_v {dv:.5f}")
if a.png:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(8, 3.6))
    ys = np.linspace(0, 1, 200)
    ax[0].plot(cellsio.line_x(c, "velocity_x", 0.5, ys), ys, label="holdfast")
    ax[0].plot(ref["u"], ref["y"], "o", mfc="none", label="Ghia et al. 1982")
    ax[0].set_xlabel("u(x=0.5) [m/s]"); ax[0].set_ylabel("y [m]"); ax[0].legend()
    ax[1].plot(ys, cellsio.line_y(c, "velocity_y", 0.5, ys))
    ax[1].plot(ref["x"], ref["v"], "o", mfc="none")
    ax[1].set_xlabel("x [m]"); ax[1].set_ylabel("v(y=0.5) [m/s]")
    fig.tight_layout(); fig.savefig(a.png, dpi=90)
