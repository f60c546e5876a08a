#pragma once
// Artificial solid velocity by elliptic relaxation (thesis 5.3, Manceau et al.):
//   c_S v^S - a_w lap v^S = c_S v,
// a smooth extension of the soil velocity into the air. Carrying the displacement with v^S instead of
// c_S v, which jumps at the soil surface, removes the spurious strain there (thesis 3.3.1, Fig. 3.19).
// Zero on walls (thesis 5.2.2), zero gradient elsewhere. In pure air only the diffusion holds v^S, the
// "weak diagonal" the thesis warns of; a_w sets its reach.
#include "holdfast/AD.hpp"

namespace holdfast {

struct EllipticSolidVelocity {
  double aw = 1e-3; // a_w [m^2] (thesis: 1e-3 for cells of ~0.01 m)

  // Diffusive face flux -a_w A (v^S_R - v^S_L)/|d| of each component.
  template <class S>
  void faceFlux(double area, double dist, const S *vSL, const S *vSR, int dim, S *F) const {
    for (int i = 0; i < dim; ++i) F[i] = -aw * area * (vSR[i] - vSL[i]) / dist;
  }
  // Cell residual V c_S (v^S - v).
  template <class S>
  void cellResidual(double volume, const S &c, const S *v, const S *vS, int dim, S *R) const {
    for (int i = 0; i < dim; ++i) R[i] = volume * c * (vS[i] - v[i]);
  }
};

} // namespace holdfast
