#pragma once
// The hold's moment on the hull from its contents' balance of angular momentum about the roll axis, in the
// hold's frame (-hull_moment contents): M_hold = sum over the cells of V rho r x b - L', with b the frame's
// body force the cells feel (gravity turned by theta, Euler, centrifugal and, if on, Coriolis) and
// L = sum of V rho r x v the contents' angular momentum relative to the hold, a global of its own
// (hull_hold_momentum [kg m^2/s per m], algebraic), whose rate the hull's row reads. Left out: the
// convective flux of angular momentum through the open top and the cells' self-advection of momentum,
// second order in the relative velocity. A cargo at rest in the hold gives exactly its inertia I_c theta''
// and its weight's moment from its discrete centre of gravity. The rows are weighted as the hull's.
#include "models/flow/FlowTerm.hpp"
#include "models/frame/HullRoll.hpp"
#include "models/frame/RollingFrameForce.hpp"
#include <memory>

namespace holdfast {

class HoldContentsMoment : public FlowTermT<HoldContentsMoment> {
public:
  // hull: the axis and the rows' weight; force: the frame's body force; coriolis: whether the cells feel
  // the Coriolis force; ig: theta's offset among the globals (omega and a follow).
  static std::unique_ptr<FlowTerm> create(Layout *layout, const HullRoll &hull,
                                          const RollingFrameForce &force, bool coriolis, int ig) {
    auto t = std::make_unique<HoldContentsMoment>();
    t->hull_ = hull;
    t->force_ = force;
    t->coriolis_ = coriolis;
    t->ig_ = ig;
    t->iv_ = layout->fields[layout->find(FieldRole::Velocity)].offset;
    t->il_ = layout->addGlobal("hull_hold_momentum", 1, false);
    return t;
  }

  template <class S> void cellGlobalResidualT(const FlowCell<S> &cell, S *RG) const {
    const double *x = cell.c.x, r[2] = {x[0] - hull_.centre[0], x[1] - hull_.centre[1]};
    const S *v = &cell.U[iv_], &w = cell.G[ig_ + 1];
    const RollState<S> roll{cell.G[ig_], w, cell.G[ig_ + 2]};
    S b[2];
    force_.at(x, roll, b);
    if (coriolis_) {
      S a[2];
      CoriolisAcceleration(w, v, a);
      b[0] += a[0];
      b[1] += a[1];
    }
    const S m = cell.rho * cell.c.volume;
    RG[ig_ + 2] -= hull_.scale * m * (r[0] * b[1] - r[1] * b[0]);
    RG[il_] -= hull_.scale * m * (r[0] * v[1] - r[1] * v[0]);
  }
  template <class S> void globalResidualT(const S *G, const S *Gdot, const StepContext &, S *RG) const {
    RG[ig_ + 2] += hull_.scale * Gdot[il_];
    RG[il_] += hull_.scale * G[il_];
  }

private:
  HullRoll hull_;
  RollingFrameForce force_;
  bool coriolis_ = true;
  int iv_ = 0, ig_ = 0, il_ = 0; // offsets: the velocity (a cell); theta and L (globals)
};

} // namespace holdfast
