#pragma once
// Eulerian displacement u (x = X + u) carried by a transport velocity v^S (thesis 3.33, 5.3):
//   conservative (the thesis):  du/dt + div(v^S u) = v^S;
//   advective (kinematically exact, D X/Dt = 0): du/dt + v^S.grad u = v^S, written as the conservative
//      form minus u div(v^S), which differs where v^S = c_S v is not solenoidal (at the soil surface).
// Face values: a convection scheme's, weighted with the flow's donor weights; gradL/gradR hold the cells'
// displacement gradients (d u_i/d x_k at i*dim + k). Upwind by default: on the quarter rotation it keeps
// det F closer to 1 than QUICK (the thesis' choice in 5.3), 1.3e-3 against 3.6e-3 at 64^2.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "models/flow/ConvectionScheme.hpp"

namespace holdfast {

enum class DisplacementForm { Conservative, Advective };
inline const char *const kDisplacementFormNames[] = {"conservative", "advective"};

struct DisplacementTransport {
  DisplacementForm form = DisplacementForm::Conservative;
  ConvectionScheme scheme{ConvectionKind::Upwind};

  // Face flux of u_i: the transport volume flux FS = v^S.n A times the face value (donor weights wL, 1 - wL).
  template <class S>
  void faceFlux(const S &FS, const S *uL, const S *uR, const S *gradL, const S *gradR, const FaceGeom &f,
                const S &wL, int dim, S *F) const {
    for (int i = 0; i < dim; ++i)
      F[i] =
          FS * scheme.donorWeighted(uL[i], uR[i], &gradL[i * dim], &gradR[i * dim], f.d, dim, f.lambda, wL);
  }
  // Boundary face flux: FS times the donor value, the cell's going out and the boundary's uB coming in.
  template <class S> void boundaryFlux(const S &FS, const S *uP, const S *uB, int dim, S *F) const {
    const bool out = value(FS) >= 0;
    for (int i = 0; i < dim; ++i) F[i] = FS * (out ? uP[i] : uB[i]);
  }
  // Cell residual V (du/dt - v^S [- u div v^S]); the face fluxes add div(v^S u).
  template <class S>
  void cellResidual(double volume, const S *u, const S *udot, const S *vS, const S &divVS, int dim,
                    S *R) const {
    for (int i = 0; i < dim; ++i) {
      R[i] = volume * (udot[i] - vS[i]);
      if (form == DisplacementForm::Advective) R[i] -= volume * u[i] * divVS;
    }
  }
};

} // namespace holdfast
