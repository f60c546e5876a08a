#!/usr/bin/python3
"""Pictures of a free-surface run: the water (or, of a granular run, the soil) fraction at every snapshot
(free_surface.png), the surge front over time from series.csv (front.png), and for 2D runs the level
h(x) = sum of c dy per cell column at every snapshot (surface.csv, one column per time).
usage: plot_free_surface.py OUTPUT_DIR [--a 0.057] [--box xmin,xmax,ymin,ymax ...]"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "lib"))
import cells as cellsio  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--a", type=float, default=0.057, help="column width for the dimensionless front [m]")
ap.add_argument("--box", action="append", default=[], help="outline of a region, e.g. a porous zone [m]")
a = ap.parse_args()
boxes = [[float(v) for v in b.split(",")] for b in a.box]

files = cellsio.snapshots(a.out)
n = len(files)
cols = min(3, n)
rows = (n + cols - 1) // cols
fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 2.4 * rows), squeeze=False)
levels = {}  # 2D: time -> (column centres, water level per column)
for ax, f in zip(axes.flat, files):
    t, c = cellsio.load(f)
    phase = "soil" if "soil" in c else "water"
    x, y = c["x"], c["y"] if "z" not in c else c["z"]
    if "z" in c:  # 3D: the mid-plane in y
        ys = np.unique(np.round(c["y"], 10))
        sel = np.isclose(c["y"], ys[len(ys) // 2])
        x, y, w = c["x"][sel], c["z"][sel], c[phase][sel]
    else:
        w = c[phase]
        xs = np.round(x, 10)
        columns = np.unique(xs)
        dx = np.median(np.diff(columns))  # column width of a uniform box mesh
        levels[t] = (columns, np.array([np.sum(w[xs == xc] * c["volume"][xs == xc]) / dx for xc in columns]))
    ax.tricontourf(x, y, np.clip(w, 0, 1), levels=np.linspace(-1e-6, 1 + 1e-6, 11), cmap="Blues")
    ax.tricontour(x, y, w, levels=[0.5], colors="k", linewidths=0.8)
    for b in boxes:
        ax.add_patch(plt.Rectangle((b[0], b[2]), b[1] - b[0], b[3] - b[2], fill=False, ec="tab:brown", ls="--", lw=0.8))
    ax.set_title(f"t = {t:.3f} s", fontsize=9)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)
for ax in list(axes.flat)[n:]:
    ax.axis("off")
fig.tight_layout()
fig.savefig(os.path.join(a.out, "free_surface.png"), dpi=90)

if levels:
    times = sorted(levels)
    with open(os.path.join(a.out, "surface.csv"), "w") as f:
        f.write("x_m," + ",".join(f"h_m_t{t:.4g}" for t in times) + "\n")
        for i, xc in enumerate(levels[times[0]][0]):
            f.write(f"{xc:.6g}," + ",".join(f"{levels[t][1][i]:.6g}" for t in times) + "\n")

rows = list(csv.DictReader(open(os.path.join(a.out, "series.csv"))))
t = np.array([float(r["time_s"]) for r in rows])
front = np.array([float(r["front_m"]) for r in rows])
ok = front > -1e299
fig, ax = plt.subplots(figsize=(4.5, 3.2))
ax.plot(t[ok] * np.sqrt(2 * 9.81 / a.a), front[ok] / a.a, label="holdfast")
ax.set_xlabel(r"$t\,\sqrt{2g/a}$")
ax.set_ylabel("front position x / a")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(a.out, "front.png"), dpi=90)
print(f"plots: {a.out}/free_surface.png, {a.out}/front.png")
