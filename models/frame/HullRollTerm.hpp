#pragma once
// The hull's roll as global unknowns of the flow (HullRoll): the fields hull_roll (theta [rad], omega
// [rad/s], differential) and hull_acceleration (d omega/dt [rad/s^2], algebraic: the Euler force of the
// rolling frame reads it in the balanced face differences, which see the globals but not their rates).
// Rows: theta' - omega, omega' - a, and the hull's equation of motion less the hold's moment, which a
// term of its own adds (HoldContentsMoment or HoldWallMoment).
#include "models/flow/FlowTerm.hpp"
#include "models/frame/HullRoll.hpp"
#include <memory>

namespace holdfast {

class HullRollTerm : public FlowTermT<HullRollTerm> {
public:
  // Adds the global fields; *offset: theta's place among the globals (omega and a follow).
  static std::unique_ptr<FlowTerm> create(Layout *layout, const HullRoll &hull, double initialAngle,
                                          int *offset) {
    auto t = std::make_unique<HullRollTerm>();
    t->hull_ = hull;
    t->theta0_ = initialAngle;
    t->ig_ = layout->addGlobal("hull_roll", 2, true);
    layout->addGlobal("hull_acceleration", 1, false);
    *offset = t->ig_;
    return t;
  }
  void initialGlobals(double *G) const override { G[ig_] = theta0_; }

  template <class S> void globalResidualT(const S *G, const S *Gdot, const StepContext &ctx, S *RG) const {
    RG[ig_] += Gdot[ig_] - G[ig_ + 1];
    RG[ig_ + 1] += Gdot[ig_ + 1] - G[ig_ + 2];
    RG[ig_ + 2] += hull_.equation(G[ig_], G[ig_ + 1], G[ig_ + 2], ctx.time);
  }

private:
  HullRoll hull_;
  double theta0_ = 0;
  int ig_ = 0; // theta's offset among the globals
};

} // namespace holdfast
