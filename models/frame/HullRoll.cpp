#include "models/frame/HoldContentsMoment.hpp"
#include "models/frame/HoldWallMoment.hpp"
#include "models/frame/HullRollTerm.hpp"
#include "models/frame/RollingFrame.hpp"
#include <cmath>

namespace holdfast {

// The defaults are the thesis' Jian Fu Star, loaded (Tab. 6.2, App. E): GM 5.0 m, k11 = 0.317 B with
// B = 31.2 m, and the cargo's share of the displacement 43 840.182 t / 57 474.825 t. A 2D hold is one
// metre of that ship: the displacement per metre is the hold's contents over that share, unless given.
PetscErrorCode CreateHullRoll(MPI_Comm comm, Layout *layout, const RollingFrameForce &force, bool coriolis,
                              const HoldContentsAbout &contents,
                              std::vector<std::unique_ptr<FlowTerm>> *terms, int *offset) {
  static const char *const moments[] = {"contents", "walls"};
  PetscInt moment = 0;
  PetscReal displacement = 0, cargoFraction = 43840.182 / 57474.825, gm = 5.0, radius = 0.317 * 31.2,
            dampingRatio = 0, heelingMoment = 0, waveMoment = 0, wavePeriod = 10, initial = 0;
  PetscBool displacementSet = PETSC_FALSE;
  PetscOptionsBegin(comm, NULL, "Hull roll (thesis 6.4, one degree of freedom per metre of ship)",
                    "holdfast");
  PetscCall(
      PetscOptionsReal("-hull_displacement",
                       "Displacement of the loaded ship per metre of length, Delta [kg/m]; default: the "
                       "hold's initial contents over -hull_cargo_fraction",
                       NULL, displacement, &displacement, &displacementSet));
  PetscCall(
      PetscOptionsReal("-hull_cargo_fraction",
                       "Share of the displacement the hold carries, when -hull_displacement is not given "
                       "[-]",
                       NULL, cargoFraction, &cargoFraction, NULL));
  PetscCall(
      PetscOptionsReal("-hull_gm", "Metacentric height GM of the loaded ship [m]", NULL, gm, &gm, NULL));
  PetscCall(PetscOptionsReal("-hull_radius_of_gyration",
                             "Roll radius of gyration k of the loaded ship about the roll axis [m]", NULL,
                             radius, &radius, NULL));
  PetscCall(PetscOptionsReal("-hull_damping_ratio",
                             "Linear roll damping as a fraction of the loaded ship's critical damping [-]",
                             NULL, dampingRatio, &dampingRatio, NULL));
  PetscCall(PetscOptionsReal("-hull_heeling_moment",
                             "A steady heeling moment M_h (wind, a shifted load) "
                             "[N m per m of ship]",
                             NULL, heelingMoment, &heelingMoment, NULL));
  PetscCall(PetscOptionsReal("-hull_wave_moment",
                             "Amplitude M_w of the wave roll moment M_w sin(2 pi t / T_w) "
                             "[N m per m of ship]",
                             NULL, waveMoment, &waveMoment, NULL));
  PetscCall(PetscOptionsReal("-hull_wave_period", "Period T_w of the wave roll moment [s]", NULL, wavePeriod,
                             &wavePeriod, NULL));
  PetscCall(
      PetscOptionsEList("-hull_moment",
                        "The hold's moment on the hull: contents (their balance of angular momentum: the "
                        "body force's moment less the rate of their relative angular momentum) or walls "
                        "(the integrated wall tractions)",
                        NULL, moments, 2, moments[moment], &moment, NULL));
  PetscCall(PetscOptionsReal("-hull_roll_initial",
                             "Initial roll angle, the hold's contents level in it [deg]", NULL, initial,
                             &initial, NULL));
  PetscOptionsEnd();
  PetscCheck(layout->find(FieldRole::Velocity) >= 0 && layout->find(FieldRole::Pressure) >= 0, comm,
             PETSC_ERR_ARG_INCOMP, "-hull_roll: the hold needs a flow (velocity and pressure)");
  PetscCheck(!displacementSet || (std::isfinite(displacement) && displacement > 0), comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-hull_displacement must be positive [kg/m], got %g", displacement);
  PetscCheck(std::isfinite(cargoFraction) && cargoFraction > 0 && cargoFraction <= 1, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "-hull_cargo_fraction must lie in (0, 1], got %g", cargoFraction);
  PetscCheck(std::isfinite(gm) && gm > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-hull_gm must be positive [m] (a ship with GM <= 0 has no upright equilibrium), got %g", gm);
  PetscCheck(std::isfinite(radius) && radius > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-hull_radius_of_gyration must be positive [m], got %g", radius);
  PetscCheck(std::isfinite(dampingRatio) && dampingRatio >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-hull_damping_ratio must not be negative, got %g", dampingRatio);
  PetscCheck(std::isfinite(waveMoment) && std::isfinite(heelingMoment), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-hull_wave_moment and -hull_heeling_moment must be finite");
  PetscCheck(std::isfinite(wavePeriod) && wavePeriod > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-hull_wave_period must be positive [s], got %g", wavePeriod);
  PetscCheck(std::isfinite(initial) && std::fabs(initial) < 90, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-hull_roll_initial must lie in (-90, 90) [deg], got %g", initial);
  const double gravity = force.gravity, *axis = force.centre;
  HoldContents hold;
  PetscCall(contents(axis, &hold));
  const double delta = displacementSet ? displacement : hold.mass / cargoFraction;
  PetscCheck(delta > hold.mass, comm, PETSC_ERR_ARG_INCOMP,
             "-hull_displacement %g kg/m: the hold alone carries %g kg/m, a hull needs a mass of its own",
             delta, hold.mass);
  const double loaded = delta * radius * radius; // the loaded ship's inertia
  HullRoll hull;
  hull.inertia = loaded - hold.inertia;
  PetscCheck(
      hull.inertia > 0, comm, PETSC_ERR_ARG_INCOMP,
      "-hull_radius_of_gyration %g m: the hold's contents alone have %g kg m^2/m about the axis, more than "
      "the loaded ship's %g; the hull would need a negative inertia",
      radius, hold.inertia, loaded);
  hull.restoring = gravity * (delta * gm + hold.mass * hold.height);
  hull.damping = 2 * dampingRatio * std::sqrt(gravity * delta * gm * loaded);
  hull.heelingMoment = heelingMoment;
  hull.waveMoment = waveMoment;
  hull.wavePeriod = wavePeriod;
  hull.scale = 1 / loaded;
  hull.centre[0] = axis[0];
  hull.centre[1] = axis[1];
  terms->push_back(HullRollTerm::create(layout, hull, initial * M_PI / 180, offset));
  if (moment == 0)
    terms->push_back(HoldContentsMoment::create(layout, hull, force, coriolis, *offset));
  else
    terms->push_back(HoldWallMoment::create(*layout, hull, *offset));
  PetscCall(PetscInfo(
      NULL,
      "hull: Delta %g kg/m, hold %g kg/m at %g m from the axis, I %g (hold %g) kg m^2/m, K %g N m/m, "
      "free roll of a rigid hold %g s\n",
      delta, hold.mass, hold.height, hull.inertia, hold.inertia, hull.restoring,
      2 * M_PI * std::sqrt(loaded / (gravity * delta * gm))));
  return 0;
}

} // namespace holdfast
