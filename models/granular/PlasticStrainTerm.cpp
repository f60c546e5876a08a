#include "models/granular/PlasticStrainTerm.hpp"

namespace holdfast {

PetscErrorCode PlasticStrainTerm::create(Layout *layout, const UpwindWeight *upwind,
                                         std::unique_ptr<FlowTerm> *term) {
  auto t = std::make_unique<PlasticStrainTerm>();
  t->carrier_ = SoilCarrier(*layout, upwind);
  t->dim_ = layout->dim;
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-granular_strain_rate_floor", &t->rateFloor_, NULL));
  t->ig_ = layout->add("plastic_strain", 1, FieldRole::Material);
  layout->follow(); // a measure of the motion: the stress reads the strain rate
  *term = std::move(t);
  return 0;
}

} // namespace holdfast
