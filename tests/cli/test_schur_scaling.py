#!/usr/bin/python3
"""Krylov iterations per Newton iteration of the near-steady cavity (Re 100, dt = 2 s, 3 steps; issue 13's
target 3) with the stabilised least-squares commutator for the pressure Schur complement
(-fieldsplit_pressure_pc_type slsc, its wall weights at their default 0.7). Target 3 asks for less than 25 %
growth per mesh doubling over three doublings; the commutator measures -8 %, +6 % and +19 % over 32^2 -> 64^2 ->
128^2 -> 256^2 (without the wall weights -7 %, +16 %, +30 %), where SIMPLE's approximation (selfp with AMG, the
default) grows by 42 %, 71 % and 90 %. Checks: the growth of each doubling below 25 %; on 64^2 at most 0.4 times
SIMPLE's iterations (measured 0.30); the same flow as SIMPLE's preconditioner, kinetic energy to 1e-9 relative
(Newton to 1e-8; measured 3e-12). Prints 'N passed, N failed'."""
import csv
import os
import re
import subprocess
import sys

exe = os.path.abspath(sys.argv[1])
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
checks = {}


def run(n, pc):
    out = os.path.abspath(f"out/test_schur_scaling/{pc}{n}")
    p = subprocess.run([exe, "-holdfast_physics", "navier-stokes", "-flow_density", "1", "-flow_viscosity", "0.01",
                        "-flow_convection", "quick", "-bc_top_velocity", "1,0", "-holdfast_dt", "2",
                        "-holdfast_time_end", "6", "-dm_plex_box_faces", f"{n},{n}", "-snes_rtol", "1e-8",
                        "-fieldsplit_pressure_pc_type", pc, "-holdfast_output", out],
                       capture_output=True, text=True)
    checks[f"{pc} on {n}^2: exit code 0"] = p.returncode == 0
    steps = re.findall(r"newton\s+(\d+)\s+krylov\s+(\d+)", p.stdout)
    newton, krylov = sum(int(a) for a, _ in steps), sum(int(b) for _, b in steps)
    energy = float(list(csv.DictReader(open(os.path.join(out, "series.csv"))))[-1]["kinetic_energy_J"]) \
        if p.returncode == 0 else float("nan")
    per = krylov / newton if newton else float("nan")
    print(f"{pc} on {n}^2: {newton} Newton iterations, {per:.1f} Krylov iterations each, kinetic energy {energy:.10g} J")
    return per, energy


slsc = {n: run(n, "slsc") for n in (32, 64, 128, 256)}
simple = run(64, "hypre")
for coarse, fine in ((32, 64), (64, 128), (128, 256)):
    growth = slsc[fine][0] / slsc[coarse][0] - 1
    print(f"growth {coarse}^2 -> {fine}^2: {100 * growth:.1f} %")
    checks[f"growth {coarse}^2 -> {fine}^2 below 25 %"] = growth < 0.25
checks["64^2: at most 0.4 times SIMPLE's iterations"] = slsc[64][0] <= 0.4 * simple[0]
rel = abs(slsc[64][1] - simple[1]) / abs(simple[1])
print(f"kinetic energy on 64^2: relative difference {rel:.1e}")
checks["64^2: the same kinetic energy to 1e-9"] = rel < 1e-9
for k, v in checks.items():
    print(("PASS " if v else "FAIL ") + k)
failed = sum(not v for v in checks.values())
print(f"{len(checks) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
