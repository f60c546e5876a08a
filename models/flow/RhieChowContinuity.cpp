#include "models/flow/RhieChowContinuity.hpp"

namespace holdfast {

PetscErrorCode RhieChowContinuity::create(MPI_Comm comm, const Layout &layout, bool harmonic,
                                          const PorousMedium *porous, const BodyForce *body,
                                          const UpwindWeight *upwind, std::unique_ptr<FlowTerm> *term) {
  auto t = std::make_unique<RhieChowContinuity>();
  PetscBool transient = PETSC_TRUE, harm = harmonic ? PETSC_TRUE : PETSC_FALSE;
  PetscOptionsBegin(comm, NULL, "Continuity and its Rhie-Chow flux", "holdfast");
  PetscCall(
      PetscOptionsBool("-flow_rhiechow_harmonic",
                       "Rhie-Chow face coefficient as the inverse of the interpolated momentum diagonals "
                       "(default: interpolated coefficients; on for granular)",
                       NULL, harm, &harm, NULL));
  PetscCall(PetscOptionsBool("-flow_rhiechow_transient",
                             "Include rho/dt in the Rhie-Chow momentum coefficient (thesis: yes)", NULL,
                             transient, &transient, NULL));
  PetscOptionsEnd();
  t->rhieChow_.transient = transient;
  t->rhieChow_.harmonic = harm;
  t->dim_ = layout.dim;
  t->porous_ = porous;
  t->body_ = body;
  t->upwind_ = upwind;
  t->iv_ = layout.fields[layout.find(FieldRole::Velocity)].offset;
  t->ip_ = layout.fields[layout.find(FieldRole::Pressure)].offset;
  *term = std::move(t);
  return 0;
}

} // namespace holdfast
