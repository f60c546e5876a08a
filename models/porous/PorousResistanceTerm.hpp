#pragma once
// The resistance of a rigid porous zone to the flow through it, rho kappa(|v|) v per unit volume
// (PorousMedium::resistance, the Forchheimer law of the zone in the formulation's velocity). The
// interphase drag of a water-saturated skeleton (thesis ch. 4) is the next term of this kind.
#include "models/flow/FlowTerm.hpp"
#include <memory>

namespace holdfast {

class PorousResistanceTerm : public FlowTermT<PorousResistanceTerm> {
public:
  // The porous medium is the flow's, which outlives the term.
  static std::unique_ptr<FlowTerm> create(const Layout &layout, const PorousMedium *porous) {
    auto t = std::make_unique<PorousResistanceTerm>();
    t->porous_ = porous;
    t->dim_ = layout.dim;
    t->iv_ = layout.fields[layout.find(FieldRole::Velocity)].offset;
    return t;
  }
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *) const {
    const S kappa = porous_->resistance(cell.m, &cell.U[iv_], dim_);
    for (int i = 0; i < dim_; ++i) cell.force[i] += cell.rho * kappa * cell.U[iv_ + i];
  }

private:
  const PorousMedium *porous_ = nullptr;
  int dim_ = 2, iv_ = 0; // offset of the velocity
};

} // namespace holdfast
