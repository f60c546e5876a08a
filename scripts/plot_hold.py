#!/usr/bin/python3
"""Pictures of a rolling-hold run (cases/rolling-hold, cases/hull-roll): the cargo and its accumulated
plastic strain (or, in runs without it, the strain norm) at up to
six snapshots (hold.png; a hull whose roll is an unknown is drawn turned by its angle, as it lies in the
sea), and from series.csv the roll angle, the normal force on the right hopper, the heeling moment of the
cargo about the roll axis (a prescribed roll's runs) and its centre of gravity over time
(hold_forces.png). With several output directories, one snapshot of each at the first of --times, side by
side (hold.png in the first directory, or --png).
With --strain norm the bottom row is the Euler-Almansi strain norm on a log scale, with the line where the
displacement's u_1 changes sign (the thesis reads its slip plane off that norm, ch. 6 digest 2.3).
usage: plot_hold.py OUTPUT_DIR [OUTPUT_DIR ...] [--times 1,8,15,...] [--strain plastic|norm] [--png FILE]"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap  # noqa: E402
import matplotlib.tri as tri  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "lib"))
import cells as cellsio  # noqa: E402

# the hold of cases/rolling-hold/hold.geo
OUTLINE = np.array([[6.35, 0], [25.91, 0], [32.26, 3.03], [32.26, 9.33], [27.81, 13.71], [4.45, 13.71],
                    [0, 9.33], [0, 3.03], [6.35, 0]])

CARGO = LinearSegmentedColormap.from_list("cargo", ["#dbe9f6", "#8c5a2b"])  # air to ore

ap = argparse.ArgumentParser()
ap.add_argument("outs", nargs="+", metavar="out")
ap.add_argument("--times", default="", help="snapshot times to show [s], default: six spread over the run")
ap.add_argument("--png", help="the snapshots' picture (default: hold.png in the first output directory)")
ap.add_argument("--strain", choices=["plastic", "norm"],
                help="the bottom row: the accumulated plastic strain (the default where the run has it) or the "
                     "strain norm, log10, with the line u_1 = 0")
a = ap.parse_args()
a.out = a.outs[0]


def snapshots(out):
    found = [cellsio.load(f) for f in cellsio.snapshots(out)]
    if not found:
        raise SystemExit(f"plot_hold: no snapshots in {out}")
    return found


wanted = [float(t) for t in a.times.split(",")] if a.times else []
if len(a.outs) > 1:  # one snapshot of each run, at the first time asked (default: the last)
    snaps, names = [], []
    for out in a.outs:
        found = snapshots(out)
        snaps.append(min(found, key=lambda s: abs(s[0] - wanted[0])) if wanted else found[-1])
        names.append(os.path.basename(os.path.normpath(out)))
else:
    snaps = snapshots(a.out)
    if wanted:
        snaps = [min(snaps, key=lambda s: abs(s[0] - t)) for t in wanted]
    else:
        snaps = [snaps[i] for i in np.unique(np.linspace(0, len(snaps) - 1, min(6, len(snaps))).round().astype(int))]
    names = None
rows = list(csv.DictReader(open(os.path.join(a.out, "series.csv"))))
col = lambda name: np.array([float(r[name]) for r in rows]) if name in rows[0] else None  # noqa: E731
t = col("time_s")
hull = col("hull_roll_0") is not None
AXIS = (16.13, 7.6)  # the roll axis of the scenes (-frame_roll_centre)


def turned(x, y, time):
    """The hold's coordinates as the hull lies at time (the hull's angle), or unchanged."""
    if not hull:
        return x, y
    th = np.interp(time, t, col("hull_roll_0"))
    dx, dy = x - AXIS[0], y - AXIS[1]
    return AXIS[0] + np.cos(th) * dx - np.sin(th) * dy, AXIS[1] + np.sin(th) * dx + np.cos(th) * dy


n = len(snaps)
fig, axes = plt.subplots(2, n, figsize=(2.6 * n, 3.4), squeeze=False)
# The bottom row: the accumulated plastic strain where the run has it (it draws shear bands however far
# the cargo slid), each snapshot on its own scale, 0 to its 99th percentile in the cargo, since it grows
# through the run; else the strain norm on a common scale, the 99th percentile of all, at most 2 (past 0.5
# the cargo has failed, thesis 6.3.2; single cells at the interface reach 1e4).
strain = "plastic_strain" if "plastic_strain" in snaps[0][1] and a.strain != "norm" else "strain_norm"
logarithmic = a.strain == "norm"  # the norm of a cargo slid by metres spans 1e-3 to 1e9


def scale(c):
    return max(1e-6, np.percentile(c[strain][c["soil"] > 0.5], 99)) if np.any(c["soil"] > 0.5) else 1


strain_max = min(2.0, max(scale(c) for _, c in snaps)) if strain in snaps[0][1] else 1
for k, (time, c) in enumerate(snaps):
    top, bottom = axes[0, k], axes[1, k]
    x, y = turned(c["x"], c["y"], time)
    top.tricontourf(x, y, np.clip(c["soil"], 0, 1), levels=np.linspace(-1e-6, 1 + 1e-6, 11), cmap=CARGO)
    top.tricontour(x, y, c["soil"], levels=[0.5], colors="k", linewidths=0.6)
    angle = f", {np.degrees(np.interp(time, t, col('hull_roll_0'))):.0f} deg" if hull else ""
    top.set_title(f"{names[k]}, t = {time:.1f} s" if names else f"t = {time:.1f} s{angle}", fontsize=8)
    if strain in c:
        # the cargo's cells' triangles only: a triangulation of the cargo's centres alone fills its concave
        # parts (the surface run up a wall) across the air
        cargo = tri.Triangulation(x, y)
        cargo.set_mask(np.any(c["soil"][cargo.triangles] <= 0.5, axis=1))
        s = np.nan_to_num(c[strain], nan=0.0)
        top_of_scale = scale(c) if strain == "plastic_strain" else strain_max
        if logarithmic:
            bottom.tricontourf(cargo, np.log10(np.maximum(s, 1e-3)), levels=np.linspace(-3, 3, 13), cmap="viridis",
                               extend="max")
            u1 = c["displacement_x"]
            if u1[c["soil"] > 0.5].min() < 0 < u1[c["soil"] > 0.5].max():
                bottom.tricontour(cargo, u1, levels=[0], colors="r", linewidths=0.8)
        else:
            bottom.tricontourf(cargo, s, levels=np.linspace(0, top_of_scale, 11), cmap="viridis", extend="max")
        if strain == "plastic_strain":
            bottom.set_title(f"0-{top_of_scale:.2g}", fontsize=7)
        bottom.tricontour(x, y, c["soil"], levels=[0.5], colors="w", linewidths=0.6)
    ox, oy = turned(OUTLINE[:, 0], OUTLINE[:, 1], time)
    for ax in (top, bottom):
        ax.plot(ox, oy, "k-", lw=0.6)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
axes[0, 0].set_ylabel("cargo fraction", fontsize=8)
axes[1, 0].set_ylabel("plastic strain" if strain == "plastic_strain" else
                     "log10 strain norm\n(u1 = 0 red)" if logarithmic else f"strain norm (0-{strain_max:.2g})",
                     fontsize=8)
fig.tight_layout()
fig.savefig(a.png or os.path.join(a.out, "hold.png"), dpi=110)
if names:
    print(f"plots: {a.png or os.path.join(a.out, 'hold.png')}")
    raise SystemExit(0)

panels = [("roll_angle_deg", "roll angle [deg]", 1), ("normal_force_hopper_right_N", "right hopper force [kN/m]", 1e-3),
          ("heeling_moment_Nm", "heeling moment [kN m/m]", 1e-3), ("soil_cog_x_m", "cargo centre x [m]", 1)]
# the hull's moment is the contents' balance, not the walls' monitor (docs/hull.md)
panels = [p for p in panels if col(p[0]) is not None and not (hull and p[0] == "heeling_moment_Nm")]
fig, axes = plt.subplots(len(panels), 1, figsize=(5.5, 1.6 * len(panels)), sharex=True, squeeze=False)
for ax, (name, label, scale) in zip(axes[:, 0], panels):
    ax.plot(t[1:], col(name)[1:] * scale, lw=1)
    ax.set_ylabel(label, fontsize=8)
    ax.grid(alpha=0.3)
    ax.tick_params(labelsize=7)
axes[-1, 0].set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(os.path.join(a.out, "hold_forces.png"), dpi=110)
print(f"plots: {a.png or os.path.join(a.out, 'hold.png')}, {a.out}/hold_forces.png")
