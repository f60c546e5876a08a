#include "models/Registry.hpp"
#include "models/flow/MixtureFlow.hpp"
#include "models/granular/DisplacementKinematics.hpp"

namespace holdfast {

PetscErrorCode CreatePhysics(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
  static const char *const names[] = {"navier-stokes", "free-surface", "granular", "kinematics"};
  PetscInt choice = 0;
  PetscOptionsBegin(comm, NULL, "Physics", "holdfast");
  PetscCall(
      PetscOptionsEList("-holdfast_physics",
                        "Equations solved: navier-stokes (velocity, pressure), free-surface (velocity, "
                        "pressure, water fraction), granular (velocity, pressure, fraction of a "
                        "rigid-perfectly-plastic soil in air, thesis ch. 3) or kinematics (the displacement "
                        "under a prescribed motion, verification)",
                        NULL, names, 4, names[0], &choice, NULL));
  PetscOptionsEnd();
  if (choice == 3)
    PetscCall(DisplacementKinematics::create(comm, mesh, physics));
  else
    PetscCall(MixtureFlow::create(comm, mesh, (MixtureFlow::Kind)choice, physics));
  return 0;
}

} // namespace holdfast
