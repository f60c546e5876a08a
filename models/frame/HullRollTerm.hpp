#pragma once
// The hull's roll as global unknowns of the flow (HullRoll): the fields hull_roll (theta [rad], omega
// [rad/s], differential) and hull_acceleration (d omega/dt [rad/s^2], algebraic: the Euler force of the
// rolling frame reads it in the balanced face differences, which see the globals but not their rates).
// Its rows: theta' - omega, omega' - a, and the equation of motion, whose moment of the hold is the sum
// over the wall faces of their force (WallForce) times the lever about the axis. All walls are the hull's.
#include "models/flow/FlowTerm.hpp"
#include "models/flow/WallForce.hpp"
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
    t->dim_ = layout->dim;
    t->iv_ = layout->fields[layout->find(FieldRole::Velocity)].offset;
    t->ip_ = layout->fields[layout->find(FieldRole::Pressure)].offset;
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
  template <class S> void boundaryGlobalResidualT(const FlowFace<S> &face, const S *F, S *RG) const {
    if (face.bc->kind != BoundaryKind::Wall) return;
    S force[3];
    WallForce(face, F, iv_, ip_, dim_, force);
    RG[ig_ + 2] -= hull_.scale * MomentAbout(hull_.centre, face.f.x, force);
  }

private:
  HullRoll hull_;
  double theta0_ = 0;
  int dim_ = 2, iv_ = 0, ip_ = 2, ig_ = 0; // offsets: velocity, pressure (in a cell), theta (globals)
};

} // namespace holdfast
