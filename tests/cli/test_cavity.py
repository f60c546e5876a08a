#!/usr/bin/python3
"""Lid-driven cavity, Re = 100, 128^2 cells: max deviation from Ghia et al. (1982) <= 0.02 for both
velocity components over the tabulated points (cases/cavity/ghia-re100.csv). Prints 'N passed, N failed'."""
import os
import re
import subprocess
import sys

exe, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
out = os.path.abspath("out/test_cavity")
subprocess.run([exe, "-options_file", "scene.opts", "-holdfast_output", out, "-holdfast_quiet", "-pc_type", "lu",
                "-pc_factor_mat_solver_type", "mumps"], cwd=os.path.join(root, "cases", "cavity"), check=True)
text = subprocess.run(["/usr/bin/python3", os.path.join(root, "scripts", "cavity_compare.py"), out,
                       "--png", os.path.join(out, "cavity.png")], capture_output=True, text=True, check=True).stdout
print(text)
du = float(re.search(r"max_deviation_u ([0-9.eE+-]+)", text).group(1))
dv = float(re.search(r"max_deviation_v ([0-9.eE+-]+)", text).group(1))
ok = du <= 0.02 and dv <= 0.02
print(f"{int(ok)} passed, {int(not ok)} failed")
sys.exit(0 if ok else 1)
