"""Scene files and options for experiments."""

# The continuation in m_c over the first 20 ms, from 1e2 s: no driver passes the first step of the Bui
# collapse at m_c = 1e5 s without it.
MC_RAMP = ["-granular_mc_initial", "1e2", "-granular_mc_ramp_time", "0.02"]


def without_direct_solver(scene, path):
    """Writes scene to path without its -ksp_type/-pc_type/-pc_factor_mat_solver_type lines, so that
    holdfast's fieldsplit preset applies (it is set only where -pc_type is not); returns path."""
    with open(scene) as f, open(path, "w") as g:
        g.writelines(l for l in f if not l.startswith(("-ksp_type", "-pc_type", "-pc_factor_mat_solver_type")))
    return path
