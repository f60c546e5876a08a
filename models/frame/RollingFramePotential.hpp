#pragma once
// The rolling frame's body force in the balanced face differences (BodyForce): the work of b - g along
// the straight segment from x to x + d, -(b(x + d/2) - g).d, beside the scene's uniform gravity g. b is
// linear in x, so the midpoint gives the segment's integral exactly, conservative part or not; the
// least-squares reconstruction of these differences is then -rho b at the cell (the antisymmetric Euler
// part cancels in d.grad(b).d), and the Rhie-Chow flux damps b's face-compact difference like gravity's.
#include "models/flow/BodyForce.hpp"
#include "models/frame/RollingFrameForce.hpp"

namespace holdfast {

class RollingFramePotential : public BodyPotentialT<RollingFramePotential> {
public:
  RollingFramePotential(const RollingFrameForce &force, const RollSource &roll)
      : force_(force), roll_(roll) {}

  template <class S>
  S differenceT(const double *x, const double *d, const S *G, const StepContext &ctx) const {
    const RollState<S> r = roll_.at(G, ctx.time);
    const double mid[2] = {x[0] + 0.5 * d[0], x[1] + 0.5 * d[1]};
    S b[2];
    force_.at(mid, r, b);
    return -(b[0] * d[0] + (b[1] + force_.gravity) * d[1]);
  }

private:
  RollingFrameForce force_;
  RollSource roll_;
};

} // namespace holdfast
