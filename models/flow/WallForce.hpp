#pragma once
// The force of the fluid on a wall face, as the flow's discrete momentum balance has it: the face's
// boundary pressure times its area vector plus the momentum flux the face terms computed through it (the
// stress flux; a wall has no convective part). The wall monitors and a hull's equation of motion read it.
#include "models/flow/FlowTerm.hpp"

namespace holdfast {

// F: the face terms' flux at a boundary face; iv, ip: the velocity's and the pressure's offsets [N per unit
// depth in 2D].
template <class S> void WallForce(const FlowFace<S> &face, const S *F, int iv, int ip, int dim, S *force) {
  for (int k = 0; k < dim; ++k) force[k] = F[iv + k] + face.UR[ip] * face.f.n[k] * face.f.area;
}

// The moment of a 2D force applied at x about the axis at centre (counterclockwise positive) [N m/m].
template <class S> S MomentAbout(const double *centre, const double *x, const S *force) {
  return (x[0] - centre[0]) * force[1] - (x[1] - centre[1]) * force[0];
}

} // namespace holdfast
