#include "models/granular/DisplacementTerm.hpp"
#include "models/granular/EulerianStrain.hpp"

namespace holdfast {

PetscErrorCode DisplacementTerm::create(MPI_Comm comm, Layout *layout, const UpwindWeight *upwind,
                                        std::unique_ptr<FlowTerm> *term) {
  auto t = std::make_unique<DisplacementTerm>();
  PetscInt form = (PetscInt)t->transport_.form, scheme = (PetscInt)t->transport_.scheme.kind;
  PetscOptionsBegin(comm, NULL, "Displacement transport (thesis 3.33)", "holdfast");
  PetscCall(PetscOptionsEList("-granular_displacement_form",
                              "Displacement transport: conservative (3.33, thesis) or advective", NULL,
                              kDisplacementFormNames, 2, kDisplacementFormNames[form], &form, NULL));
  PetscCall(PetscOptionsEList("-granular_displacement_scheme", "Face value of the displacement", NULL,
                              kConvectionNames, 4, kConvectionNames[scheme], &scheme, NULL));
  PetscOptionsEnd();
  t->transport_.form = (DisplacementForm)form;
  t->transport_.scheme.kind = (ConvectionKind)scheme;
  t->carrier_ = SoilCarrier(*layout, upwind);
  t->dim_ = layout->dim;
  t->iu_ = layout->add("displacement", layout->dim, FieldRole::Displacement);
  layout->follow(); // the rigid-plastic stress reads the strain rate, not the displacement
  *term = std::move(t);
  return 0;
}

void DisplacementTerm::cellDerived(const double *, const double *Q, double *out) const {
  const EulerianStrain e(&Q[iu_ * dim_], dim_);
  out[0] = e.thesisNorm;
  out[1] = e.textbookNorm;
  out[2] = e.detF;
}

} // namespace holdfast
