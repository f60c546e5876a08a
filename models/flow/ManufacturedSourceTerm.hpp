#pragma once
// The momentum source f of a manufactured solution, so that its exact fields solve the discrete
// equations up to the truncation error (verification, -mms).
#include "models/flow/FlowTerm.hpp"
#include "models/flow/ManufacturedSolution.hpp"
#include <memory>

namespace holdfast {

class ManufacturedSourceTerm : public FlowTermT<ManufacturedSourceTerm> {
public:
  // The manufactured solution is the flow's, which outlives the term.
  static std::unique_ptr<FlowTerm> create(int dim, const ManufacturedSolution *mms) {
    auto t = std::make_unique<ManufacturedSourceTerm>();
    t->mms_ = mms;
    t->dim_ = dim;
    return t;
  }
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *) const {
    double source[3] = {0, 0, 0};
    mms_->momentumSource(cell.c.x, cell.ctx.time, dim_, source);
    for (int i = 0; i < dim_; ++i) cell.force[i] -= source[i];
  }

private:
  const ManufacturedSolution *mms_ = nullptr;
  int dim_ = 2;
};

} // namespace holdfast
