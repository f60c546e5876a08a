#pragma once
// The Coriolis force of the rolling hold, -2 rho omega e3 x v per unit volume, on the velocity relative to
// the hold: the non-inertial frame's only velocity-dependent part, implicit in the momentum rows (the AD
// Jacobian gets its skew velocity-velocity block).
#include "models/flow/FlowTerm.hpp"
#include "models/frame/RollingFrameForce.hpp"
#include <memory>

namespace holdfast {

class CoriolisTerm : public FlowTermT<CoriolisTerm> {
public:
  static std::unique_ptr<FlowTerm> create(const Layout &layout, const RollSource &roll) {
    auto t = std::make_unique<CoriolisTerm>();
    t->roll_ = roll;
    t->iv_ = layout.fields[layout.find(FieldRole::Velocity)].offset;
    return t;
  }
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *) const {
    S a[2];
    CoriolisAcceleration(roll_.at(cell.G, cell.ctx.time).rate, &cell.U[iv_], a);
    // the force rho a, with the minus sign of a source in the residual
    cell.force[0] -= cell.rho * a[0];
    cell.force[1] -= cell.rho * a[1];
  }

private:
  RollSource roll_;
  int iv_ = 0; // offset of the velocity
};

} // namespace holdfast
