#include "models/granular/SolidVelocityTerm.hpp"

namespace holdfast {

PetscErrorCode SolidVelocityTerm::create(MPI_Comm comm, Layout *layout, std::unique_ptr<FlowTerm> *term) {
  auto t = std::make_unique<SolidVelocityTerm>();
  PetscOptionsBegin(comm, NULL, "Elliptic solid velocity (thesis 5.3)", "holdfast");
  PetscCall(PetscOptionsReal("-granular_elliptic_aw", "Elliptic-relaxation constant a_w of (5.3) [m^2]", NULL,
                             t->elliptic_.aw, &t->elliptic_.aw, NULL));
  PetscOptionsEnd();
  PetscCheck(t->elliptic_.aw > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-granular_elliptic_aw must be positive [m^2]");
  t->dim_ = layout->dim;
  t->iv_ = layout->fields[layout->find(FieldRole::Velocity)].offset;
  t->is_ = layout->add("solid_velocity", layout->dim, FieldRole::Auxiliary);
  layout->follow(); // only the displacement reads it
  *term = std::move(t);
  return 0;
}

} // namespace holdfast
