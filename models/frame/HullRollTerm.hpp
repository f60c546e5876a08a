#pragma once
// The hull's roll as global unknowns of the flow (HullRoll): the fields hull_roll (theta [rad], omega
// [rad/s], differential), hull_acceleration (d omega/dt [rad/s^2], algebraic: the Euler force of the
// rolling frame reads it in the balanced face differences, which see the globals but not their rates) and,
// for the hold's moment from its contents, hull_hold_momentum (L [kg m^2/s per m], algebraic).
// Rows: theta' - omega, omega' - a, the equation of motion, and L's definition.
//
// The moment of the hold on the hull, M_hold, in one of two forms (-hull_moment):
// - contents (the default): the contents' own balance of angular momentum about the axis, in the hold's
//   frame, M_hold = sum over the cells of V rho r x b - L', with b the frame's body force the cells feel
//   (gravity turned by theta, Euler, centrifugal and, if on, Coriolis) and L = sum of V rho r x v the
//   contents' angular momentum relative to the hold (its convective flux through the open top, and the
//   cell's self-advection of momentum, are left out: second order in the relative velocity). A rigid
//   cargo gives exactly I_c theta'' and its weight's moment about the axis from its discrete centre of
//   gravity.
// - walls: the sum over the wall faces of their force (WallForce) times the lever about the axis, the
//   integrated tractions. All walls are the hull's.
#include "models/flow/FlowTerm.hpp"
#include "models/flow/WallForce.hpp"
#include "models/frame/HullRoll.hpp"
#include "models/frame/RollingFrameForce.hpp"
#include <memory>

namespace holdfast {

enum class HullMoment { Contents, Walls };

class HullRollTerm : public FlowTermT<HullRollTerm> {
public:
  // Adds the global fields; *offset: theta's place among the globals (omega and a follow). force: the
  // frame's body force, coriolis: whether the cells feel the Coriolis force (the contents' moment).
  static std::unique_ptr<FlowTerm> create(Layout *layout, const HullRoll &hull, HullMoment moment,
                                          const RollingFrameForce &force, bool coriolis, double initialAngle,
                                          int *offset) {
    auto t = std::make_unique<HullRollTerm>();
    t->hull_ = hull;
    t->moment_ = moment;
    t->force_ = force;
    t->coriolis_ = coriolis;
    t->theta0_ = initialAngle;
    t->dim_ = layout->dim;
    t->iv_ = layout->fields[layout->find(FieldRole::Velocity)].offset;
    t->ip_ = layout->fields[layout->find(FieldRole::Pressure)].offset;
    t->ig_ = layout->addGlobal("hull_roll", 2, true);
    layout->addGlobal("hull_acceleration", 1, false);
    if (moment == HullMoment::Contents) t->il_ = layout->addGlobal("hull_hold_momentum", 1, false);
    *offset = t->ig_;
    return t;
  }
  void initialGlobals(double *G) const override { G[ig_] = theta0_; }

  template <class S> void globalResidualT(const S *G, const S *Gdot, const StepContext &ctx, S *RG) const {
    RG[ig_] += Gdot[ig_] - G[ig_ + 1];
    RG[ig_ + 1] += Gdot[ig_ + 1] - G[ig_ + 2];
    RG[ig_ + 2] += hull_.equation(G[ig_], G[ig_ + 1], G[ig_ + 2], ctx.time);
    if (il_ >= 0) {
      RG[ig_ + 2] += hull_.scale * Gdot[il_];
      RG[il_] += hull_.scale * G[il_];
    }
  }
  template <class S> void cellGlobalResidualT(const FlowCell<S> &cell, S *RG) const {
    if (il_ < 0) return;
    const double *x = cell.c.x, r[2] = {x[0] - hull_.centre[0], x[1] - hull_.centre[1]};
    const S *v = &cell.U[iv_], &w = cell.G[ig_ + 1];
    const RollState<S> roll{cell.G[ig_], w, cell.G[ig_ + 2]};
    S b[2];
    force_.at(x, roll, b);
    if (coriolis_) {
      b[0] += 2.0 * w * v[1];
      b[1] -= 2.0 * w * v[0];
    }
    const S m = cell.rho * cell.c.volume;
    RG[ig_ + 2] -= hull_.scale * m * (r[0] * b[1] - r[1] * b[0]);
    RG[il_] -= hull_.scale * m * (r[0] * v[1] - r[1] * v[0]);
  }
  template <class S> void boundaryGlobalResidualT(const FlowFace<S> &face, const S *F, S *RG) const {
    if (moment_ != HullMoment::Walls || face.bc->kind != BoundaryKind::Wall) return;
    S force[3];
    WallForce(face, F, iv_, ip_, dim_, force);
    RG[ig_ + 2] -= hull_.scale * MomentAbout(hull_.centre, face.f.x, force);
  }

private:
  HullRoll hull_;
  HullMoment moment_ = HullMoment::Contents;
  RollingFrameForce force_;
  bool coriolis_ = true;
  double theta0_ = 0;
  int dim_ = 2, iv_ = 0, ip_ = 2, ig_ = 0,
      il_ = -1; // offsets: velocity, pressure (a cell); theta, L (globals)
};

} // namespace holdfast
