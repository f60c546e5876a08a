#pragma once
// Newtonian stress with the mixture rule of the heavy phase's fraction (MixtureProperties), or the single
// fluid's constant viscosity.
#include "models/flow/MixtureProperties.hpp"
#include "models/flow/StressModel.hpp"

namespace holdfast {

class NewtonianMixtureStress : public StressModelT<NewtonianMixtureStress> {
public:
  // ip, ic: offsets of the pressure and the heavy fraction (-1: one fluid)
  NewtonianMixtureStress(const MixtureProperties *mix, int dim, int iv, int ip, int ic)
      : mix_(mix), dim_(dim), iv_(iv), ip_(ip), ic_(ic) {}
  template <class S>
  S cellViscosityT(const CellGeom &, const S *, const S *, const S &heavy, const StepContext &) const {
    return mix_->mu(heavy);
  }
  template <class S> S faceStateViscosityT(const FlowFace<S> &face) const {
    return mix_->mu(FaceState<S>(face, dim_, iv_, ip_, ic_).heavy);
  }

private:
  const MixtureProperties *mix_; // the flow's, which outlives the model
  int dim_, iv_, ip_, ic_;
};

} // namespace holdfast
