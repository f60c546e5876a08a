#include "models/Registry.hpp"
#include "models/flow/MixtureFlow.hpp"
#include "models/granular/DisplacementKinematics.hpp"
#include <string>

namespace holdfast {

namespace {

using Creator = PhysicsCreator;

PetscErrorCode CreateNavierStokes(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
  return MixtureFlow::create(comm, mesh, MixtureFlow::Kind::SinglePhase, physics);
}
PetscErrorCode CreateFreeSurface(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
  return MixtureFlow::create(comm, mesh, MixtureFlow::Kind::FreeSurface, physics);
}
PetscErrorCode CreateGranular(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
  return MixtureFlow::create(comm, mesh, MixtureFlow::Kind::Granular, physics);
}

// The problems by name (PETSc's idiom, as -snes_type and -ts_type): a new problem is one line here.
const struct {
  const char *name;
  Creator create;
} kProblems[] = {{"navier-stokes", CreateNavierStokes},
                 {"free-surface", CreateFreeSurface},
                 {"granular", CreateGranular},
                 {"kinematics", DisplacementKinematics::create}};

PetscFunctionList problems = nullptr;

PetscErrorCode DestroyProblems() {
  PetscCall(PetscFunctionListDestroy(&problems));
  return 0;
}

PetscErrorCode RegisterProblems() {
  if (problems) return 0;
  for (const auto &p : kProblems) PetscCall(PetscFunctionListAdd(&problems, p.name, p.create));
  PetscCall(PetscRegisterFinalize(DestroyProblems));
  return 0;
}

} // namespace

PetscErrorCode RegisterPhysics(const char *name, PhysicsCreator create) {
  PetscCall(RegisterProblems());
  PetscCall(PetscFunctionListAdd(&problems, name, create));
  return 0;
}

PetscErrorCode CreatePhysics(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
  PetscCall(RegisterProblems());
  char name[256] = "navier-stokes";
  PetscOptionsBegin(comm, NULL, "Physics", "holdfast");
  PetscCall(PetscOptionsFList("-holdfast_physics",
                              "Equations solved: navier-stokes (velocity, pressure), free-surface (velocity, "
                              "pressure, water fraction), granular (velocity, pressure, fraction of a "
                              "rigid-perfectly-plastic soil in air, thesis ch. 3) or kinematics (the "
                              "displacement under a prescribed motion, verification)",
                              NULL, problems, name, name, sizeof name, NULL));
  PetscOptionsEnd();
  Creator create = nullptr;
  PetscCall(PetscFunctionListFind(problems, name, &create));
  if (!create) {
    std::string known;
    for (const auto &p : kProblems) known += std::string(" ") + p.name;
    SETERRQ(comm, PETSC_ERR_ARG_UNKNOWN_TYPE,
            "Unknown -holdfast_physics %s; known:%s (and any registered by "
            "RegisterPhysics)",
            name, known.c_str());
  }
  PetscCall(create(comm, mesh, physics));
  return 0;
}

} // namespace holdfast
