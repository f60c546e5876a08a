#pragma once
// Face value of a convected cell quantity (thesis App. A.1-A.4): upwind (UDS), central (CDS),
// the flux blending of UDS and CDS (the thesis: 70 % CDS) and the kappa = 1/2 QUICK scheme, whose
// far-upwind value on unstructured meshes comes from the upwind cell's gradient.
#include "holdfast/AD.hpp"

namespace holdfast {

enum class ConvectionKind { Upwind, Central, Blended, Quick };
inline const char *const kConvectionNames[] = {"uds", "cds", "blend", "quick"};

struct ConvectionScheme {
  ConvectionKind kind = ConvectionKind::Blended;
  double blending = 0.7; // weight of CDS in the blended scheme [-]

  // phiL, phiR: cell values; gradL, gradR: their gradients; d = x_R - x_L; lambda: CDS weight of R;
  // fromLeft: the flux goes from L to R.
  template <class S>
  S faceValue(const S &phiL, const S &phiR, const S *gradL, const S *gradR, const double *d, int dim,
              double lambda, bool fromLeft) const {
    const S upwind = fromLeft ? phiL : phiR;
    const S central = (1.0 - lambda) * phiL + lambda * phiR;
    switch (kind) {
    case ConvectionKind::Upwind:
      return upwind;
    case ConvectionKind::Central:
      return central;
    case ConvectionKind::Blended:
      return upwind + blending * (central - upwind);
    case ConvectionKind::Quick: {
      // Theta_f = Theta_U + 1/4 [(1 + k)(Theta_D - Theta_U) + (1 - k)(Theta_U - Theta_UU)], k = 1/2,
      // with Theta_U - Theta_UU = 2 grad(Theta_U).d_UD - (Theta_D - Theta_U).
      const double kappa = 0.5, sign = fromLeft ? 1.0 : -1.0;
      const S down = fromLeft ? phiR : phiL;
      const S *gradU = fromLeft ? gradL : gradR;
      S gd = 0.0;
      for (int k = 0; k < dim; ++k) gd += gradU[k] * (sign * d[k]);
      return upwind + 0.25 * ((1 + kappa) * (down - upwind) + (1 - kappa) * (2.0 * gd - (down - upwind)));
    }
    }
    return central;
  }

  // The face value seen by a flux whose donor is the left cell with weight wL and the right one with
  // 1 - wL (the flow's smoothed upwind switch); a negligible donor is not evaluated.
  template <class S>
  S donorWeighted(const S &phiL, const S &phiR, const S *gradL, const S *gradR, const double *d, int dim,
                  double lambda, const S &wL) const {
    const S wR = 1.0 - wL;
    S phi = 0.0;
    if (value(wL) > 1e-15) phi += wL * faceValue(phiL, phiR, gradL, gradR, d, dim, lambda, true);
    if (value(wR) > 1e-15) phi += wR * faceValue(phiL, phiR, gradL, gradR, d, dim, lambda, false);
    return phi;
  }
};

} // namespace holdfast
