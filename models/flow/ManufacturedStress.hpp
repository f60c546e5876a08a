#pragma once
// The manufactured solution's viscosity mu(x), at cell and face centres alike (verification).
#include "models/flow/ManufacturedSolution.hpp"
#include "models/flow/StressModel.hpp"

namespace holdfast {

class ManufacturedStress : public StressModelT<ManufacturedStress> {
public:
  explicit ManufacturedStress(const ManufacturedSolution *mms) : mms_(mms) {}
  template <class S>
  S cellViscosityT(const CellGeom &c, const S *, const S *, const S &, const StepContext &) const {
    return S(mms_->viscosityAt(c.x));
  }
  template <class S> S faceViscosityT(const FlowFace<S> &face) const {
    return S(mms_->viscosityAt(face.f.x));
  }

private:
  const ManufacturedSolution *mms_;
};

} // namespace holdfast
