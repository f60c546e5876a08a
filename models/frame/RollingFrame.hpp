#pragma once
// A hold that rolls about a centre (thesis 6.3.1): reads the -frame_* options and gives the flow the
// frame's body force (in the balanced differences) and its terms: in the non-inertial form the Coriolis
// force, and with -hull_roll the hull whose roll is an unknown (HullRollTerm) instead of a prescribed one.
#include "models/flow/BodyForce.hpp"
#include "models/flow/FlowTerm.hpp"
#include "models/frame/HullRoll.hpp"
#include "models/frame/RollingFrameForce.hpp"
#include "models/frame/RollState.hpp"
#include <functional>
#include <memory>
#include <petscsys.h>
#include <vector>

namespace holdfast {

// What the flow's monitors need of the roll: its axis, and its angle from the time and the globals.
struct RollingFrameInfo {
  double centre[2] = {0, 0}; // rotation centre [m]
  RollSource roll;
};

// The hold's initial contents about an axis, computed only when a hull needs them.
using HoldContentsAbout = std::function<PetscErrorCode(const double *axis, HoldContents *)>;

// Without -frame_roll_amplitude or -hull_roll the hold stands still: *potential stays null and no term is
// added.
PetscErrorCode CreateRollingFrame(MPI_Comm comm, Layout *layout, const GravityPotential &gravity,
                                  const HoldContentsAbout &contents,
                                  std::unique_ptr<BodyPotential> *potential,
                                  std::vector<std::unique_ptr<FlowTerm>> *terms, RollingFrameInfo *info);

// Reads the -hull_* options: the hull's data per metre from the loaded ship's less the hold's contents.
// Appends the hull's terms: its rows (HullRollTerm) and the hold's moment on it (HoldContentsMoment or
// HoldWallMoment).
// force: the frame's body force (its centre is the roll axis); coriolis: whether the cells feel the
// Coriolis force.
PetscErrorCode CreateHullRoll(MPI_Comm comm, Layout *layout, const RollingFrameForce &force, bool coriolis,
                              const HoldContentsAbout &contents,
                              std::vector<std::unique_ptr<FlowTerm>> *terms, int *offset);

} // namespace holdfast
