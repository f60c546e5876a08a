#pragma once
// -flow_pressure_level mean as a term of the flow that owns a global unknown: the Lagrange multiplier
// lambda (global field pressure_level) enters every continuity row, and its own row is the zero-mean
// condition, a sum over all cells (PressureLevel has the scalings and why lambda = 0 at the solution).
#include "models/flow/FlowTerm.hpp"
#include "models/flow/PressureLevel.hpp"
#include <memory>

namespace holdfast {

class PressureLevelTerm : public FlowTermT<PressureLevelTerm> {
public:
  // Adds the global field; level: its scalings.
  static std::unique_ptr<FlowTerm> create(Layout *layout, const PressureLevel &level) {
    auto t = std::make_unique<PressureLevelTerm>();
    t->level_ = level;
    t->ip_ = layout->fields[layout->find(FieldRole::Pressure)].offset;
    t->il_ = layout->addGlobal("pressure_level", 1, false);
    return t;
  }

  template <class S> void cellResidualT(const FlowCell<S> &cell, S *R) const {
    R[ip_] += level_.continuity(cell.c, cell.G[il_]);
  }
  template <class S> void cellGlobalResidualT(const FlowCell<S> &cell, S *RG) const {
    RG[il_] = level_.constraint(cell.c, cell.U[ip_], cell.ctx.timeStep);
  }

private:
  PressureLevel level_;
  int ip_ = 0, il_ = 0; // offsets of the pressure (in a cell) and of lambda (in the global block)
};

} // namespace holdfast
