#!/usr/bin/python3
"""3D column collapse on a coarse hexahedral mesh runs through on 2 MPI ranks, conserving the water
volume (1e-10 relative) with 0 <= c <= 1 and a front that has left the column. Prints 'N passed, N failed'."""
import csv
import os
import subprocess
import sys

exe, root, mpiexec = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
out = os.path.abspath("out/test_dambreak3d")
p = subprocess.run([mpiexec, "-n", "2", "--oversubscribe", exe, "-options_file", "scene.opts", "-holdfast_output", out,
                    "-holdfast_quiet", "-holdfast_time_end", "0.06"], cwd=os.path.join(root, "cases", "dam-break-3d"))
rows = list(csv.DictReader(open(os.path.join(out, "series.csv")))) if p.returncode == 0 else []
checks = {"exit code 0": p.returncode == 0}
if rows:
    v0 = float(rows[0]["water_volume_m3"])
    drift = max(abs(float(r["water_volume_m3"]) - v0) / v0 for r in rows)
    cmin = min(float(r["min_water"]) for r in rows)
    cmax = max(float(r["max_water"]) for r in rows)
    front = float(rows[-1]["front_m"])
    print(f"3D collapse: {len(rows) - 1} steps, volume drift {drift:.1e}, c in [{cmin:.1e}, {cmax}], front {front:.4f} m")
    checks.update({"water volume conserved": drift < 1e-10, "0 <= c <= 1": cmin >= -1e-15 and cmax <= 1 + 1e-15,
                   "front left the column": front > 0.057})
for k, v in checks.items():
    print(("PASS " if v else "FAIL ") + k)
failed = sum(not v for v in checks.values())
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
