#pragma once
// Physics by name (-holdfast_physics). A scene models no more than it needs: each entry allocates
// only the fields its equations use.
#include "holdfast/Mesh.hpp"
#include "holdfast/Physics.hpp"
#include <memory>

namespace holdfast {

PetscErrorCode CreatePhysics(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics);

// Adds a problem to -holdfast_physics from outside the models (as SNESRegister does): a test's own
// physics, or an application's.
using PhysicsCreator = PetscErrorCode (*)(MPI_Comm, const Mesh &, std::unique_ptr<Physics> *);
PetscErrorCode RegisterPhysics(const char *name, PhysicsCreator create);

} // namespace holdfast
