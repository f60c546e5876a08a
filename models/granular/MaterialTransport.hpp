#pragma once
// A field carried with the material by a transport velocity v^S, with a source s per unit volume:
//   conservative (the thesis' displacement, 3.33):      dq/dt + div(v^S q) = s;
//   advective (kinematically exact, D q/Dt = s):        dq/dt + v^S.grad q = s, written as the conservative
//      form minus q div(v^S), which differs where v^S = c_S v is not solenoidal (at the soil surface).
// The Eulerian displacement u (x = X + u) has s = v^S (5.3); the accumulated plastic strain s = c_S
// lambda_dot. Face values: a convection scheme's, weighted with the flow's donor weights; gradL/gradR hold
// the cells' gradients (d q_i/d x_k at i*dim + k). Upwind by default: on the quarter rotation it keeps det F
// closer to 1 than QUICK (the thesis' choice in 5.3), 1.3e-3 against 3.6e-3 at 64^2.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "models/flow/ConvectionScheme.hpp"

namespace holdfast {

enum class DisplacementForm { Conservative, Advective };
inline const char *const kDisplacementFormNames[] = {"conservative", "advective"};

struct MaterialTransport {
  DisplacementForm form = DisplacementForm::Conservative;
  ConvectionScheme scheme{ConvectionKind::Upwind};

  // Face flux of the n components q_i: the transport volume flux FS = v^S.n A times the face value (donor
  // weights wL, 1 - wL).
  template <class S>
  void faceFlux(const S &FS, const S *qL, const S *qR, const S *gradL, const S *gradR, const FaceGeom &f,
                const S &wL, int n, int dim, S *F) const {
    for (int i = 0; i < n; ++i)
      F[i] =
          FS * scheme.donorWeighted(qL[i], qR[i], &gradL[i * dim], &gradR[i * dim], f.d, dim, f.lambda, wL);
  }
  // Boundary face flux: FS times the donor value, the cell's going out and the boundary's qB coming in.
  template <class S> void boundaryFlux(const S &FS, const S *qP, const S *qB, int n, S *F) const {
    const bool out = value(FS) >= 0;
    for (int i = 0; i < n; ++i) F[i] = FS * (out ? qP[i] : qB[i]);
  }
  // Cell residual V (dq/dt - s [- q div v^S]); the face fluxes add div(v^S q).
  template <class S>
  void cellResidual(double volume, const S *q, const S *qdot, const S *source, const S &divVS, int n,
                    S *R) const {
    for (int i = 0; i < n; ++i) {
      R[i] = volume * (qdot[i] - source[i]);
      if (form == DisplacementForm::Advective) R[i] -= volume * q[i] * divVS;
    }
  }
};

} // namespace holdfast
