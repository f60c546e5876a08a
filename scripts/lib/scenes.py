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


def hold_mesh_arguments(ap, h):
    """Adds --h (default h), --fine and --grow, the options of cases/rolling-hold's hold.geo, to ap."""
    ap.add_argument("--h", type=float, default=h, help="cell size of hold.geo [m]")
    ap.add_argument("--fine", type=float,
                    help="height up to which the rows are h high [m] (hold.geo's fine; default: the side walls' top)")
    ap.add_argument("--grow", type=float, help="ratio of each row above --fine to the one below (hold.geo's, 1.2)")


def hold_mesh(out, a, make=True):
    """The path of cases/rolling-hold's hold meshed with a's --h, --fine and --grow (hold_mesh_arguments) in
    the directory out; gmsh makes it when make is set and it is missing."""
    name, numbers = f"hold-h{a.h:.4g}", ["-setnumber", "h", str(a.h)]
    for key in ("fine", "grow"):
        if getattr(a, key) is not None:
            name += f"-{key}{getattr(a, key):.4g}"
            numbers += ["-setnumber", key, str(getattr(a, key))]
    msh = os.path.join(out, name + ".msh")
    if make and not os.path.exists(msh):
        geo = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "cases",
                           "rolling-hold", "hold.geo")
        # into a temporary file, renamed on success: gmsh writes its output even where the .geo stops it
        tmp = msh + ".tmp.msh"
        subprocess.run(["gmsh", "-v", "1", "-2", "-format", "msh41"] + numbers + ["-o", tmp, geo], check=True)
        os.replace(tmp, msh)
    return msh
