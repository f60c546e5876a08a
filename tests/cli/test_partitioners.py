#!/usr/bin/python3
"""The METIS shell partitioner (-holdfast_partitioner metis) and PETSc's PTScotch give the same
2-rank column collapse: monitors agree to 1e-8 relative (the Newton tolerance is 1e-10). And two
2-rank runs of the Bui collapse with a deterministic linear solver (GMRES, block Jacobi with LU) write
the same series.csv to the last digit but for the wall time: the partition, the assembly and the ghost
exchange repeat themselves bit for bit (MUMPS's parallel factors do not: docs/granular.md).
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
series = []
for run in ("a", "b"):
    out = os.path.abspath(f"out/test_repeatable_{run}")
    p = subprocess.run([mpiexec, "-n", "2", "--oversubscribe", exe, "-options_file",
                        os.path.join(root, "cases", "granular-collapse", "scene.opts"), "-dm_plex_box_faces", "30,10",
                        "-granular_mc_initial", "1e2", "-granular_mc_ramp_time", "0.02", "-holdfast_steps_max", "8",
                        "-ksp_type", "gmres", "-pc_type", "bjacobi", "-sub_pc_type", "lu", "-ksp_rtol", "1e-10",
                        "-holdfast_output_interval", "0", "-holdfast_output", out, "-holdfast_quiet"],
                       capture_output=True, text=True)
    checks[f"repeat {run}: exit code 0"] = p.returncode == 0
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv")))) if p.returncode == 0 else []
    series.append([{k: v for k, v in r.items() if k != "wall_s"} for r in rows])
print(f"two 2-rank runs of the Bui collapse: {len(series[0])} and {len(series[1])} rows")
checks["two 2-rank runs write the same series.csv, 8 steps"] = len(series[0]) == 9 and series[0] == series[1]
for k, v in checks.items():
    print(("PASS " if v else "FAIL ") + k)
failed = sum(not v for v in checks.values())
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
