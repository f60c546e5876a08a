#include "models/frame/RollingFrame.hpp"
#include "models/frame/CoriolisTerm.hpp"
#include "models/frame/RollingFramePotential.hpp"
#include <cmath>

namespace holdfast {

PetscErrorCode CreateRollingFrame(MPI_Comm comm, Layout *layout, const GravityPotential &gravity,
                                  const HoldContentsAbout &contents,
                                  std::unique_ptr<BodyPotential> *potential,
                                  std::vector<std::unique_ptr<FlowTerm>> *terms, RollingFrameInfo *info) {
  static const char *const forms[] = {"literal", "noninertial"};
  PetscReal amplitude = 0, period = 10, centre[2] = {0, 0};
  PetscInt form = (PetscInt)FrameForm::NonInertial, ncentre = 2;
  PetscBool rolling = PETSC_FALSE, withCoriolis = PETSC_TRUE, coriolisSet = PETSC_FALSE,
            centreSet = PETSC_FALSE, hull = PETSC_FALSE;
  PetscOptionsBegin(comm, NULL, "Rolling hold (thesis 6.3.1)", "holdfast");
  PetscCall(PetscOptionsReal("-frame_roll_amplitude",
                             "Roll amplitude A_R of the prescribed roll A_R sin(2 pi t / T_R) (6.8) [deg]; "
                             "the hold rolls only when this is given",
                             NULL, amplitude, &amplitude, &rolling));
  PetscCall(PetscOptionsReal("-frame_roll_period", "Roll period T_R [s]", NULL, period, &period, NULL));
  PetscCall(
      PetscOptionsBool("-hull_roll",
                       "The hull's roll is an unknown of the Newton system, turned by the hold's contents "
                       "(-hull_moment) and the -hull_* moments, instead of a prescribed roll",
                       NULL, hull, &hull, NULL));
  PetscCall(PetscOptionsRealArray("-frame_roll_centre",
                                  "Rotation centre x1,x2 (the ship's centre of gravity) [m]", NULL, centre,
                                  &ncentre, &centreSet));
  PetscCall(
      PetscOptionsEList("-frame_form",
                        "Body force of the rolling hold: literal (the thesis' 6.11, everything turned by "
                        "R(alpha), no Coriolis) or noninertial (gravity seen from the hold, Euler, "
                        "centrifugal and Coriolis terms)",
                        NULL, forms, 2, forms[form], &form, NULL));
  PetscCall(PetscOptionsBool("-frame_coriolis",
                             "Coriolis force -2 omega x v in the momentum rows (noninertial form)", NULL,
                             withCoriolis, &withCoriolis, &coriolisSet));
  PetscOptionsEnd();
  if (!rolling && !hull) return 0;
  PetscCheck(
      !(rolling && hull), comm, PETSC_ERR_ARG_INCOMP,
      "-frame_roll_amplitude prescribes the roll and -hull_roll makes it an unknown: give one of them");
  PetscCheck(layout->dim == 2, comm, PETSC_ERR_SUP, "%s: the rolling hold is two-dimensional",
             hull ? "-hull_roll" : "-frame_roll_amplitude");
  PetscCheck(std::isfinite(amplitude) && std::fabs(amplitude) < 90, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-frame_roll_amplitude must lie in (-90, 90) [deg], got %g", amplitude);
  PetscCheck(std::isfinite(period) && period > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-frame_roll_period must be positive [s], got %g", period);
  PetscCheck(!centreSet || ncentre == 2, comm, PETSC_ERR_ARG_SIZ,
             "-frame_roll_centre needs 2 components, got %d", (int)ncentre);
  PetscCheck(std::isfinite(centre[0]) && std::isfinite(centre[1]), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-frame_roll_centre must be finite [m]");
  PetscCheck(gravity.g[0] == 0 && gravity.g[1] < 0, comm, PETSC_ERR_ARG_INCOMP,
             "The rolling hold turns gravity (0, -g): -flow_gravity must point along -x2, got (%g, %g)",
             gravity.g[0], gravity.g[1]);
  PetscCheck(!(coriolisSet && withCoriolis && form == (PetscInt)FrameForm::Literal), comm,
             PETSC_ERR_ARG_INCOMP,
             "-frame_coriolis: the literal form (6.11) has no Coriolis term; use -frame_form noninertial");
  // The literal form's angle turns the lateral gravity the other way (its alpha is -theta): the hold's
  // weight would push the hull further over.
  PetscCheck(!(hull && form == (PetscInt)FrameForm::Literal), comm, PETSC_ERR_ARG_INCOMP,
             "-hull_roll: the hull rolls in the non-inertial frame; the literal form (6.11) turns gravity "
             "the other way. Use -frame_form noninertial");
  RollingFrameForce force;
  force.form = (FrameForm)form;
  force.gravity = -gravity.g[1];
  force.centre[0] = centre[0];
  force.centre[1] = centre[1];
  RollSource roll;
  roll.prescribed.amplitude = amplitude * M_PI / 180;
  roll.prescribed.period = period;
  if (hull) {
    const bool cellsFeelCoriolis = force.form == FrameForm::NonInertial && withCoriolis;
    PetscCall(CreateHullRoll(comm, layout, force, cellsFeelCoriolis, contents, terms, &roll.hull));
  }
  *potential = std::make_unique<RollingFramePotential>(force, roll);
  info->centre[0] = centre[0];
  info->centre[1] = centre[1];
  info->roll = roll;
  if (force.form == FrameForm::NonInertial && withCoriolis)
    terms->push_back(CoriolisTerm::create(*layout, roll));
  return 0;
}

} // namespace holdfast
