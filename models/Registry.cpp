#include "models/Registry.hpp"
#include "models/flow/MixtureFlow.hpp"

namespace holdfast {

PetscErrorCode CreatePhysics(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
  static const char *const names[] = {"navier-stokes", "free-surface"};
  PetscInt choice = 0;
  PetscOptionsBegin(comm, NULL, "Physics", "holdfast");
  PetscCall(
      PetscOptionsEList("-holdfast_physics",
                        "Equations solved: navier-stokes (velocity, pressure) or free-surface (velocity, "
                        "pressure, water fraction)",
                        NULL, names, 2, names[0], &choice, NULL));
  PetscOptionsEnd();
  PetscCall(MixtureFlow::create(comm, mesh, choice == 1, physics));
  return 0;
}

} // namespace holdfast
