#pragma once
// Newtonian stress with the mixture rule of the heavy phase's fraction (MixtureProperties), or the single
// fluid's constant viscosity.
#include "models/flow/MixtureProperties.hpp"
#include "models/flow/StressModel.hpp"

namespace holdfast {

class NewtonianMixtureStress : public StressModelT<NewtonianMixtureStress> {
public:
  explicit NewtonianMixtureStress(const MixtureProperties *mix) : mix_(mix) {}
  template <class S>
  S cellViscosityT(const CellGeom &, const S *, const S *, const S &heavy, const StepContext &) const {
    return mix_->mu(heavy);
  }
  // A Newtonian viscosity has no state of the face to be evaluated at but the fraction, and the phases
  // combine as the harmonic mean of the cells' (as the soil's face rule combines them).
  template <class S> S faceStateViscosityT(const FlowFace<S> &face) const {
    if (face.boundary) return face.muL;
    return FaceViscosity{FaceViscosityKind::Harmonic}.average(face.muL, face.muR, face.f.lambda);
  }

private:
  const MixtureProperties *mix_; // the flow's, which outlives the model
};

} // namespace holdfast
