#pragma once
// Eulerian displacement u (x = X + u) carried by a transport velocity v^S (thesis 3.33, 5.3):
//   conservative (the thesis):  du/dt + div(v^S u) = v^S;
//   advective (kinematically exact, D X/Dt = 0): du/dt + v^S.grad u = v^S, written as the conservative
//      form minus u div(v^S), which differs where v^S = c_S v is not solenoidal (at the soil surface).
// Face values: the convection scheme's (default QUICK, thesis 5.3) from the donor cell, weighted with the
// flow's donor weights; gradQ holds the cells' displacement gradients (d u_i/d x_k at i*dim + k).
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "models/flow/ConvectionScheme.hpp"

namespace holdfast {

enum class DisplacementForm { Conservative, Advective };
inline const char *const kDisplacementFormNames[] = {"conservative", "advective"};

struct DisplacementTransport {
  DisplacementForm form = DisplacementForm::Conservative;

  // Face flux of u_i: the transport volume flux FS = v^S.n A times the donor value (weights wL, 1 - wL).
  template <class S> void faceFlux(const S &FS, const S *uL, const S *uR, const S &wL, int dim, S *F) const {
    for (int i = 0; i < dim; ++i) F[i] = FS * (wL * uL[i] + (1.0 - wL) * uR[i]);
  }
  // Cell residual V (du/dt - v^S [+ u div v^S]).
  template <class S>
  void cellResidual(double volume, const S *u, const S *udot, const S *vS, const S &divVS, int dim,
                    S *R) const {
    for (int i = 0; i < dim; ++i) {
      R[i] = volume * (udot[i] - vS[i]);
      if (form == DisplacementForm::Advective) R[i] += volume * u[i] * divVS;
    }
  }
};

} // namespace holdfast
