#pragma once
// The hold's moment on the hull from the integrated wall tractions (-hull_moment walls): the sum over the
// wall faces of their force (WallForce, the flow's boundary pressure and stress flux) times the lever about
// the roll axis, weighted as the hull's row. All walls are the hull's. docs/hull.md: why this is not the
// default.
#include "models/flow/FlowTerm.hpp"
#include "models/flow/WallForce.hpp"
#include "models/frame/HullRoll.hpp"
#include <memory>

namespace holdfast {

class HoldWallMoment : public FlowTermT<HoldWallMoment> {
public:
  // hull: the axis and the row's weight; ig: theta's offset among the globals (the acceleration is ig + 2).
  static std::unique_ptr<FlowTerm> create(const Layout &layout, const HullRoll &hull, int ig) {
    auto t = std::make_unique<HoldWallMoment>();
    t->hull_ = hull;
    t->ig_ = ig;
    t->dim_ = layout.dim;
    t->iv_ = layout.fields[layout.find(FieldRole::Velocity)].offset;
    t->ip_ = layout.fields[layout.find(FieldRole::Pressure)].offset;
    return t;
  }
  template <class S> void boundaryGlobalResidualT(const FlowFace<S> &face, const S *F, S *RG) const {
    if (face.bc->kind != BoundaryKind::Wall) return;
    S force[3];
    WallForce(face, F, iv_, ip_, dim_, force);
    RG[ig_ + 2] -= hull_.scale * MomentAbout(hull_.centre, face.f.x, force);
  }

private:
  HullRoll hull_;
  int dim_ = 2, iv_ = 0, ip_ = 2, ig_ = 0; // offsets: velocity, pressure (a cell); theta (globals)
};

} // namespace holdfast
