"""Scene files for experiments."""


def without_direct_solver(scene, path):
    """Writes scene to path without its -ksp_type/-pc_type/-pc_factor_mat_solver_type lines, so that
    holdfast's fieldsplit preset applies (it is set only where -pc_type is not); returns path."""
    with open(scene) as f, open(path, "w") as g:
        g.writelines(l for l in f if not l.startswith(("-ksp_type", "-pc_type", "-pc_factor_mat_solver_type")))
    return path
