#!/usr/bin/python3
"""A 3D free-surface scene on a coarse hexahedral mesh runs through on 2 MPI ranks, conserving the water
volume (to --drift relative) with 0 <= c <= 1 (and, with --front, a front that has left x = FRONT).
usage: test_scene3d.py EXE ROOT MPIEXEC SCENE TIME_END [--drift 1e-10] [--front X] [PETSc options...]
Prints 'N passed, N failed'."""
import argparse
import csv
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
for name in ("exe", "root", "mpiexec", "scene", "time_end"):
    ap.add_argument(name)
ap.add_argument("--drift", type=float, default=1e-10)
ap.add_argument("--front", type=float)
a, extra = ap.parse_known_args()
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
out = os.path.abspath(f"out/test_{a.scene}")
p = subprocess.run([a.mpiexec, "-n", "2", "--oversubscribe", os.path.abspath(a.exe), "-options_file", "scene.opts",
                    "-holdfast_output", out, "-holdfast_quiet", "-holdfast_time_end", a.time_end] + extra,
                   cwd=os.path.join(os.path.abspath(a.root), "cases", a.scene))
rows = list(csv.DictReader(open(os.path.join(out, "series.csv")))) if p.returncode == 0 else []
checks = {"exit code 0": p.returncode == 0}
if rows:
    v0 = float(rows[0]["water_volume_m3"])
    drift = max(abs(float(r["water_volume_m3"]) - v0) / v0 for r in rows)
    cmin = min(float(r["min_water"]) for r in rows)
    cmax = max(float(r["max_water"]) for r in rows)
    front = float(rows[-1]["front_m"])
    print(f"{a.scene}: {len(rows) - 1} steps, volume drift {drift:.1e}, c in [{cmin:.1e}, {cmax}], front {front:.4f} m")
    checks.update({f"water volume conserved to {a.drift:g}": drift < a.drift,
                   "0 <= c <= 1": cmin >= -1e-15 and cmax <= 1 + 1e-15})
    if a.front is not None:
        checks[f"front beyond x = {a.front}"] = front > a.front
for k, v in checks.items():
    print(("PASS " if v else "FAIL ") + k)
failed = sum(not v for v in checks.values())
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
