#!/usr/bin/python3
"""The METIS shell partitioner (-holdfast_partitioner metis) and PETSc's PTScotch give the same
2-rank column collapse: monitors agree to 1e-8 relative (the Newton tolerance is 1e-10).
Prints 'N passed, N failed'."""
import csv
import os
import subprocess
import sys

exe, root, mpiexec = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
last, checks = {}, {}
for part in ("petsc", "metis"):
    out = os.path.abspath(f"out/test_partitioner_{part}")
    p = subprocess.run([mpiexec, "-n", "2", "--oversubscribe", exe, "-options_file",
                        os.path.join(root, "cases", "dam-break", "scene.opts"), "-dm_plex_box_faces", "30,18",
                        "-holdfast_time_end", "0.01", "-snes_rtol", "1e-10", "-snes_atol", "1e-12", "-ksp_rtol", "1e-10",
                        "-holdfast_partitioner", part, "-holdfast_output", out, "-holdfast_quiet"],
                       capture_output=True, text=True)
    checks[f"{part}: exit code 0"] = p.returncode == 0
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv")))) if p.returncode == 0 else [{}]
    last[part] = rows[-1]
for q in ("kinetic_energy_J", "max_speed_m_s", "water_volume_m3"):
    a, b = float(last["petsc"].get(q, "nan")), float(last["metis"].get(q, "nan"))
    rel = abs(a - b) / abs(a)
    print(f"{q}: PTScotch {a:.12g}, METIS {b:.12g} (rel {rel:.1e})")
    checks[f"{q} agrees"] = rel < 1e-8
for k, v in checks.items():
    print(("PASS " if v else "FAIL ") + k)
failed = sum(not v for v in checks.values())
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
