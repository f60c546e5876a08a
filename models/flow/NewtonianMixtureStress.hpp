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

private:
  const MixtureProperties *mix_; // the flow's, which outlives the model
};

} // namespace holdfast
