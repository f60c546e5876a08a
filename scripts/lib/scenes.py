"""Scene files and options for experiments."""
import os
import subprocess

# The continuation in m_c over the first 20 ms, from 1e2 s: no driver passes the first step of the Bui
# collapse at m_c = 1e5 s without it.
MC_RAMP = ["-granular_mc_initial", "1e2", "-granular_mc_ramp_time", "0.02"]


def without_direct_solver(scene, path):
    """Writes scene to path without its -ksp_type/-pc_type/-pc_factor_mat_solver_type lines, so that
    holdfast's fieldsplit preset applies (it is set only where -pc_type is not); returns path."""
    with open(scene) as f, open(path, "w") as g:
        g.writelines(l for l in f if not l.startswith(("-ksp_type", "-pc_type", "-pc_factor_mat_solver_type")))
    return path


def hold_mesh(out, h, make=True):
    """The path of cases/rolling-hold's hold meshed at cell size h [m] in the directory out; gmsh makes it
    when make is set and it is missing."""
    msh = os.path.join(out, f"hold-h{h:.4g}.msh")
    if make and not os.path.exists(msh):
        geo = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "cases",
                           "rolling-hold", "hold.geo")
        subprocess.run(["gmsh", "-v", "1", "-2", "-format", "msh41", "-setnumber", "h", str(h), "-o", msh, geo],
                       check=True)
    return msh
