#!/usr/bin/python3
"""Command-line behaviour of the holdfast executable: bad input gives one clear message and a non-zero
exit without output files; -help lists options with units; -snes_test_jacobian agrees; the
matrix-free and coloured finite-difference Jacobians run. Prints 'N passed, N failed'."""
import os
import re
import shutil
import subprocess
import sys

exe = sys.argv[1]
work = os.path.abspath("out/test_cli")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
cavity = "-dm_plex_box_faces 8,8 -flow_density 1 -flow_viscosity 0.01 -bc_top_velocity 1,0 -holdfast_quiet".split()
passed = failed = 0


def run(args, out="run"):
    p = subprocess.run([exe, *args, "-holdfast_output", os.path.join(work, out)], capture_output=True, text=True,
                       errors="replace", timeout=300)
    return p.returncode, p.stdout + p.stderr


def check(name, ok, detail=""):
    global passed, failed
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else "\n" + detail[-2000:]))
    passed, failed = passed + ok, failed + (not ok)


bad = [
    ("unknown physics", ["-holdfast_physics", "lava"], r"lava.*navier-stokes|navier-stokes.*lava"),
    ("missing mesh file", ["-dm_plex_filename", "/nonexistent/tank.msh"], r"does not exist"),
    ("unknown boundary condition", ["-bc_top_type", "teleport"], r"teleport.*wall|wall.*teleport"),
    ("unknown boundary region", ["-bc_ceiling_type", "wall"], r"names no boundary region.*top"),
    ("negative density", ["-flow_density", "-1"], r"Densities must be positive"),
    ("water fraction out of range", ["-holdfast_physics", "free-surface", "-bc_top_water", "2"], r"must lie in \[0, 1\]"),
    ("non-positive time step", ["-holdfast_dt", "0"], r"-holdfast_dt must be positive"),
    ("unknown driver", ["-holdfast_driver", "piso"], r"piso.*monolithic.*simple"),
    ("tangled mesh", ["-holdfast_mesh_distortion", "3"], r"inverted or tangled cell"),
    ("negative outlet column density", ["-bc_top_type", "outlet", "-bc_top_pressure_density", "-1"],
     r"bc_top_pressure_density must not be negative"),
    ("outlet origin with a missing coordinate", ["-bc_top_type", "outlet", "-bc_top_pressure_origin", "1"],
     r"bc_top_pressure_origin needs 2 coordinates"),
    ("SIMPLE relaxation out of range", ["-holdfast_driver", "simple", "-simple_relax_pressure", "1.5"],
     r"relaxation factors must lie in \(0, 1\]"),
    ("porous zone without a formulation", ["-porous_zone0_box", "0,0.5,0,0.5"], r"-porous_formulation is none"),
    ("porosity out of range", ["-porous_formulation", "f1", "-porous_zone0_box", "0,0.5,0,0.5",
                               "-porous_zone0_porosity", "1.5"], r"porosity must lie in \(0, 1\]"),
    ("unknown resistance law", ["-porous_formulation", "f1", "-porous_zone0_box", "0,0.5,0,0.5",
                                "-porous_zone0_law", "magic"], r"magic.*ergun|ergun.*magic"),
    ("grain law without D50", ["-porous_formulation", "f1", "-porous_zone0_box", "0,0.5,0,0.5",
                               "-porous_zone0_law", "ergun", "-porous_zone0_alpha", "150"], r"D50 > 0"),
    ("porous region the mesh lacks", ["-porous_formulation", "f1", "-porous_zone0_region", "rock"],
     r"no region of that name"),
    ("porous region without cells", ["-porous_formulation", "f1", "-porous_zone0_region", "left"],
     r"region left holds no cells"),
    ("friction angle of 90 degrees", ["-holdfast_physics", "granular", "-granular_friction_angle", "90"],
     r"friction_angle must lie in \[0, 90\)"),
    ("non-positive m_c", ["-holdfast_physics", "granular", "-granular_mc", "0"], r"granular_mc must be positive"),
    ("arctan shift out of range", ["-holdfast_physics", "granular", "-vof_interpolation_shift", "0.7"],
     r"shift must lie in \(-0.5, 0.5\)"),
    ("non-positive a_w", ["-holdfast_physics", "granular", "-granular_displacement",
                          "-granular_displacement_velocity", "elliptic", "-granular_elliptic_aw", "0"],
     r"granular_elliptic_aw must be positive"),
    ("m_c ramp without a start", ["-holdfast_physics", "granular", "-granular_mc_ramp_time", "0.01"],
     r"needs 0 < -granular_mc_initial"),
    ("negative added mass", ["-porous_formulation", "f1", "-porous_zone0_box", "0,0.5,0,0.5",
                             "-porous_zone0_added_mass", "-1"], r"added_mass must be >= 0"),
    ("mean pressure level beside an outlet", ["-bc_right_type", "outlet", "-flow_pressure_level", "mean"],
     r"an outlet already fixes the pressure level"),
    ("boundary pressure level without an outlet", ["-flow_pressure_level", "boundary"], r"no outlet"),
    ("gravity with a missing component", ["-flow_gravity", "1"], r"-flow_gravity needs 2 components"),
    ("non-finite gravity", ["-flow_gravity", "0,nan"], r"-flow_gravity must be finite"),
    ("water level without gravity", ["-holdfast_physics", "free-surface", "-flow_gravity", "0,0", "-ic_water_level",
                                     "0.5"], r"-flow_gravity is zero"),
    ("hydrostatic boxes under oblique gravity", ["-holdfast_physics", "free-surface", "-flow_gravity", "1,-9",
                                                 "-ic_water_box", "0,0.5,0,0.5"], r"give the initial water by"),
    ("non-finite mesh rotation", ["-holdfast_mesh_rotation", "inf"], r"must be finite"),
    ("a box of zero cells", ["-dm_plex_box_faces", "0,4"], r"positive number of cells in every direction"),
    ("an empty box", ["-dm_plex_box_upper", "0,1"], r"must exceed -dm_plex_box_lower"),
    ("a roll of 90 degrees", ["-holdfast_physics", "free-surface", "-frame_roll_amplitude", "90"],
     r"-frame_roll_amplitude must lie in \(-90, 90\) \[deg\]"),
    ("a roll period of zero", ["-holdfast_physics", "free-surface", "-frame_roll_amplitude", "5",
                               "-frame_roll_period", "0"], r"-frame_roll_period must be positive"),
    ("a roll centre of one number", ["-holdfast_physics", "free-surface", "-frame_roll_amplitude", "5",
                                     "-frame_roll_centre", "1"], r"-frame_roll_centre needs 2 components"),
    ("the Coriolis term in the literal form", ["-holdfast_physics", "free-surface", "-frame_roll_amplitude", "5",
                                               "-frame_form", "literal", "-frame_coriolis", "1"],
     r"literal form \(6.11\) has no Coriolis term"),
    ("a rolling hold under sideways gravity", ["-holdfast_physics", "free-surface", "-frame_roll_amplitude", "5",
                                               "-flow_gravity", "-9.81,0"], r"must point along -x2"),
    ("a heap of two numbers", ["-holdfast_physics", "granular", "-ic_soil_heap", "4,0.1"],
     r"-ic_soil_heap needs h_max,s,x_c"),
    ("a heap of negative curvature", ["-holdfast_physics", "granular", "-ic_soil_heap", "4,-0.1,0.5"],
     r"s >= 0"),
    ("a prescribed roll and the hull's", ["-holdfast_physics", "free-surface", "-hull_roll", "-frame_roll_amplitude",
                                          "5"], r"give one of them"),
    ("the hull in the literal frame", ["-holdfast_physics", "free-surface", "-hull_roll", "-frame_form", "literal"],
     r"Use -frame_form noninertial"),
    ("a hull of zero GM", ["-holdfast_physics", "free-surface", "-hull_roll", "-hull_gm", "0"],
     r"-hull_gm must be positive \[m\]"),
    ("a cargo fraction above one", ["-holdfast_physics", "free-surface", "-hull_roll", "-hull_cargo_fraction", "1.5"],
     r"-hull_cargo_fraction must lie in \(0, 1\]"),
    ("a hull lighter than its hold", ["-holdfast_physics", "free-surface", "-ic_water_level", "0.5", "-hull_roll",
                                      "-hull_displacement", "100"], r"a hull needs a mass of its own"),
    ("a partitioned coupling without globals", ["-holdfast_globals_coupling", "partitioned"],
     r"this scene has no global unknowns"),
    ("a relaxation above one", ["-holdfast_physics", "free-surface", "-hull_roll", "-holdfast_globals_coupling",
                                "partitioned", "-holdfast_globals_relaxation", "2"],
     r"-holdfast_globals_relaxation must lie in \(0, 1\]"),
    ("a hull of negative inertia", ["-holdfast_physics", "free-surface", "-ic_water_level", "0.5", "-hull_roll",
                                    "-hull_radius_of_gyration", "0.01"], r"negative inertia"),
    ("a total pressure on a wall", ["-bc_top_total_pressure"], r"-bc_top_total_pressure applies to an outlet"),
    ("the displacement after the step under IDA", ["-holdfast_physics", "granular", "-granular_displacement",
                                                   "-holdfast_integrator", "ida", "-holdfast_followers", "after"],
     r"-holdfast_followers after needs the monolithic driver.*-holdfast_followers coupled"),
    ("a line search share of one half", ["-snes_linesearch_type", "l2refine", "-snes_linesearch_l2refine_share",
                                         "0.5"], r"-snes_linesearch_l2refine_share must lie in \[0, 0.5\)"),
    ("a negative stall window", ["-holdfast_stall_iterations", "-1"],
     r"-holdfast_stall_iterations must not be negative"),
    ("a negative linear stall window", ["-holdfast_linear_stall_iterations", "-1", "-holdfast_driver", "simple"],
     r"-holdfast_linear_stall_iterations must not be negative"),
    ("a negative count of kept preconditioner solves", ["-holdfast_pc_reuse_its", "-1"],
     r"-holdfast_pc_reuse_its must not be negative"),
    ("kept factors under a direct solve", ["-holdfast_pc_reuse_its", "5", "-ksp_type", "preonly"],
     r"-holdfast_pc_reuse_its needs a Krylov method"),
    ("kept factors under SIMPLE", ["-holdfast_pc_reuse_its", "5", "-holdfast_driver", "simple"],
     r"-holdfast_pc_reuse_its: for the monolithic driver with PETSc TS"),
    ("a Courant fraction of one", ["-holdfast_physics", "granular", "-vof_courant_fraction_min", "1"],
     r"-vof_courant_fraction_min must lie in \[0, 1\)"),
    ("a negative Newton target", ["-holdfast_newton_target", "-2"], r"-holdfast_newton_target must not be negative"),
    ("a commutator's wall weight of zero", ["-fieldsplit_pressure_pc_type", "slsc",
                                             "-fieldsplit_pressure_pc_slsc_wall_scale", "0"],
     r"-pc_slsc_wall_scale must lie in \(0, 1\]"),
    ("a Newton target under SIMPLE", ["-holdfast_newton_target", "5", "-holdfast_driver", "simple"],
     r"-holdfast_newton_target: for the monolithic driver"),
    ("a Newton target under error control", ["-holdfast_newton_target", "5", "-ts_adapt_type", "basic"],
     r"-ts_adapt_type basic sets its own"),
    ("an unknown Courant measure", ["-holdfast_cfl_measure", "fluxes"],
     r"Unknown option fluxes for -holdfast_cfl_measure. Available options: speed flux"),
]
for name, args, pattern in bad:
    out = "bad_" + re.sub(r"\W", "_", name)
    code, text = run(cavity + args, out)
    check(f"bad input, {name}: non-zero exit, clear message, no output",
          code != 0 and re.search(pattern, text, re.S) is not None and not os.path.exists(os.path.join(work, out)),
          text)

# -holdfast_newton_target 2 on the cavity's fixed step of 1 s (4 Newton iterations from rest): after a step of n
# > 2 iterations the next is at most max(1/2, 2/n) of it, after one of n <= 2 it grows back by 20 % a step
# (to the 6 digits of series.csv).
code, text = run(cavity + "-holdfast_dt 1 -holdfast_time_end 6 -holdfast_newton_target 2".split(), "newton_target")
rows = [r.split(",") for r in open(os.path.join(work, "newton_target", "series.csv")).read().split()[1:]] \
    if code == 0 else []
steps = [(float(r[2]), int(r[3])) for r in rows[1:]]  # (dt, Newton iterations) of each step
cut = [(a, b) for a, b in zip(steps, steps[1:]) if a[1] > 2]
check("-holdfast_newton_target cuts the step after a solve above the target by target / iterations",
      code == 0 and len(cut) >= 2 and all(b[0] <= a[0] * max(0.5, 2 / a[1]) * (1 + 1e-5) for a, b in cut)
      and all(b[0] <= 1.2 * a[0] * (1 + 1e-5) for a, b in zip(steps, steps[1:]) if a[1] <= 2), text + str(steps))

code, text = run(cavity + "-holdfast_dt 0.1 -holdfast_time_end 0.2 -pc_type lu -flow_viscosty 0.02".split())
check("an option nobody reads (a typo) is named in a warning after the first step",
      code == 0 and "option -flow_viscosty was given but not used" in text and "warning: option -pc_type" not in text,
      text)

code, text = run(["-help"] + cavity)
check("-help lists holdfast options with units, only those of the scene's terms",
      code == 0 and "-holdfast_time_end" in text and "[s]" in text and "-bc_top_type" in text and "[Pa s]" in text
      and "-simple_relax_velocity" in text and "-vof_scheme" not in text and "-granular_mc" not in text, text)
code, text = run(["-help", "-holdfast_physics", "free-surface"] + cavity)
check("-help of a free-surface scene lists the fraction's options", code == 0 and "-vof_scheme" in text
      and "-ic_water_level" in text and "-granular_mc" not in text and "-frame_roll_amplitude" in text
      and "[deg]" in text, text)
code, text = run(["-help", "-holdfast_physics", "free-surface", "-hull_roll"] + cavity)
check("-help with -hull_roll lists the hull's options with units", code == 0 and "-hull_gm" in text
      and "-hull_wave_moment" in text and "[N m per m of ship]" in text and "-hull_moment" in text, text)

# A drifting initial state keeps every face flux away from the upwind switch.
code, text = run(cavity + "-ic_velocity 0.1,0.05 -holdfast_dt 0.1 -holdfast_time_end 0.3 -pc_type lu "
                          "-snes_test_jacobian".split())
ratios = [float(v) for v in re.findall(r"\|\|J - Jfd\|\|_F/\|\|J\|\|_F = ([0-9.eE+-]+)", text)]
check(f"-snes_test_jacobian agrees (max ratio {max(ratios) if ratios else float('nan'):.2e})",
      code == 0 and ratios and max(ratios) < 1e-6, text)

for flag in (["-snes_mf_operator"], ["-snes_fd_color"]):
    code, text = run(cavity + "-holdfast_dt 0.1 -holdfast_time_end 0.3 -pc_type lu".split() + flag +
                     ["-snes_converged_reason"])
    check(f"{flag[0]} runs and converges", code == 0 and "DIVERGED" not in text and "CONVERGED" in text, text)

# A solve that cannot converge: steps are rejected, the run stops with a message and a non-zero exit,
# and what was written (series, snapshots of accepted states) stays, without NaN.
code, text = run("-holdfast_physics free-surface -dm_plex_box_faces 12,8 -dm_plex_box_upper 0.285,0.171 "
                 "-ic_water_box 0,0.057,0,0.114 -holdfast_dt 5e-3 -holdfast_time_end 0.1 -pc_type lu "
                 "-snes_max_it 2 -ts_max_reject 3 -holdfast_quiet".split(), "failing")
series = open(os.path.join(work, "failing", "series.csv")).read() if os.path.exists(os.path.join(work, "failing", "series.csv")) else ""
snaps = [f for f in os.listdir(os.path.join(work, "failing")) if f.startswith("cells.")] if series else []
check("failed solve: rejected steps, clear message, output kept, no NaN",
      code != 0 and "Time stepping failed" in text and series.count("\n") >= 2 and "nan" not in series.lower()
      and len(snaps) >= 2 and all("nan" not in open(os.path.join(work, "failing", f)).read().lower() for f in snaps),
      text)

# No leak: PETSc's -malloc_dump lists every block not freed at the end, here through checkpoints, a
# restart and the granular scene's displacement.
leaks = r"\[ ?\d+\] ?\d+ bytes"
code, text = run("-holdfast_physics free-surface -dm_plex_box_faces 12,8 -ic_water_box 0,0.4,0,0.6 -holdfast_steps_max 4 "
                 "-holdfast_checkpoint_interval 1e-9 -holdfast_quiet -malloc_debug -malloc_dump".split(), "leaks")
first = sorted(f for f in os.listdir(os.path.join(work, "leaks")) if f.startswith("checkpoint."))[0] if code == 0 else ""
code2, text2 = run(["-holdfast_physics", "free-surface", "-dm_plex_box_faces", "12,8", "-holdfast_steps_max", "6",
                    "-holdfast_quiet", "-holdfast_restart", os.path.join(work, "leaks", first), "-malloc_debug",
                    "-malloc_dump"], "leaks")
code3, text3 = run(["-options_file", os.path.join(os.path.dirname(__file__), "..", "..", "cases", "granular-collapse",
                                                  "scene.opts"), "-dm_plex_box_faces", "15,5", "-holdfast_steps_max", "2",
                    "-holdfast_quiet", "-malloc_debug", "-malloc_dump"], "leaks_granular")
check("-malloc_dump finds no unfreed memory (checkpoints, restart, granular)",
      code == code2 == code3 == 0 and not re.search(leaks, text + text2 + text3), text + text2 + text3)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
