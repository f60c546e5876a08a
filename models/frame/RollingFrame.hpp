#pragma once
// A hold that rolls about a centre (thesis 6.3.1): reads the -frame_* options and gives the flow the
// frame's body force (in the balanced differences) and, in the non-inertial form, the Coriolis term.
#include "models/flow/BodyForce.hpp"
#include "models/flow/FlowTerm.hpp"
#include "models/frame/RollState.hpp"
#include <memory>
#include <petscsys.h>

namespace holdfast {

// What the flow's monitors need of the roll: its axis and its angle over time.
struct RollingFrameInfo {
  double centre[2] = {0, 0}; // rotation centre [m]
  PrescribedRoll roll;
};

// Without -frame_roll_amplitude the hold stands still: *potential and *coriolis stay null.
PetscErrorCode CreateRollingFrame(MPI_Comm comm, const Layout &layout, const GravityPotential &gravity,
                                  std::unique_ptr<BodyPotential> *potential,
                                  std::unique_ptr<FlowTerm> *coriolis, RollingFrameInfo *info);

} // namespace holdfast
