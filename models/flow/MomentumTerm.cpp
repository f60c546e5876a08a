#include "models/flow/MomentumTerm.hpp"

namespace holdfast {

PetscErrorCode MomentumTerm::create(MPI_Comm comm, const Layout &layout, const MixtureProperties *mix,
                                    const PorousMedium *porous, const StressModel *stress,
                                    std::unique_ptr<FlowTerm> *term) {
  auto t = std::make_unique<MomentumTerm>();
  ConvectionScheme &cs = t->convection_;
  PetscInt convection = (PetscInt)cs.kind;
  PetscOptionsBegin(comm, NULL, "Momentum", "holdfast");
  PetscCall(PetscOptionsEList("-flow_convection", "Momentum convection scheme", NULL, kConvectionNames, 4,
                              kConvectionNames[convection], &convection, NULL));
  PetscCall(PetscOptionsReal("-flow_blending", "CDS weight of the blended convection scheme [-]", NULL,
                             cs.blending, &cs.blending, NULL));
  PetscOptionsEnd();
  PetscCheck(cs.blending >= 0 && cs.blending <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-flow_blending must lie in [0, 1], got %g", cs.blending);
  cs.kind = (ConvectionKind)convection;
  t->dim_ = layout.dim;
  t->mix_ = mix;
  t->porous_ = porous;
  t->stress_ = stress;
  t->iv_ = layout.fields[layout.find(FieldRole::Velocity)].offset;
  *term = std::move(t);
  return 0;
}

} // namespace holdfast
