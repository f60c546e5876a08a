#pragma once
// HRIC compressive face value of the phase fraction (Muzaferija et al.; thesis Sec. 2.2.4).
// Every branch of the normalised-variable diagram is written as a linear combination of cell values,
// so no division by (c_A - c_U) reaches the derivatives: the AD Jacobian of a converged step is the
// exact derivative of the discrete HRIC scheme wherever it is differentiable.
#include "holdfast/AD.hpp"
#include <cmath>

namespace holdfast {

enum class FractionScheme { Hric, Upwind, Central };
inline const char *const kFractionSchemeNames[] = {"hric", "upwind", "cds"};

struct HricFaceValue {
  FractionScheme scheme = FractionScheme::Hric;
  double angleExponent = 0.5; // C_theta of the angle blend [-]
  double smoothing = 0;       // width delta of the rounded corners of the normalised diagram [-]

  // cD, cA: donor and acceptor values; gradD: donor gradient; dDA: x_A - x_D; courant: |F| dt / V_D.
  template <class S>
  S faceValue(const S &cD, const S &cA, const S *gradD, const double *dDA, int dim, double lambdaA,
              const S &courant) const {
    if (scheme == FractionScheme::Upwind) return cD;
    if (scheme == FractionScheme::Central) return (1.0 - lambdaA) * cD + lambdaA * cA;
    S gd = 0.0, g2 = 0.0;
    double d2 = 0;
    for (int k = 0; k < dim; ++k) {
      gd += gradD[k] * dDA[k];
      g2 += gradD[k] * gradD[k];
      d2 += dDA[k] * dDA[k];
    }
    const S cU = cA - 2.0 * gd; // far-upwind value on unstructured meshes
    const double den = value(cA) - value(cU);
    if (std::fabs(den) < 1e-12) return cD;
    const double cDn = (value(cD) - value(cU)) / den; // normalised donor value
    // Bounded downwind scheme in physical variables: cf = cD + den B(cDn) with the tent B(x) = min(x, 1 - x)
    // on [0, 1], 0 outside. Its corners at x = 0 and 1 lie where cD equals cU or cA, which is where
    // iterates clipped into [0, 1] land, and there Newton's one-sided derivative can point the wrong way.
    // A smoothing width delta rounds those two corners by parabolas (B = x^2 / (2 delta) on [0, delta]):
    // C1 there and still zero outside [0, 1], so the scheme stays bounded and is at most delta den / 2
    // less compressive. delta = 0 is the sharp HRIC.
    const double delta = smoothing;
    S cf;
    if (cDn < 0.0 || cDn > 1.0)
      cf = cD;
    else if (cDn < delta)
      cf = cD + (cD - cU) * (cD - cU) / (2.0 * delta * (cA - cU));
    else if (cDn > 1.0 - delta)
      cf = cD + (cA - cD) * (cA - cD) / (2.0 * delta * (cA - cU));
    else if (cDn < 0.5)
      cf = 2.0 * cD - cU - 0.5 * delta * (cA - cU);
    else
      cf = cA - 0.5 * delta * (cA - cU);
    // Courant blend: full compression below Co = 0.3, upwind above 0.7.
    S wCo = 1.0;
    if (value(courant) > 0.7)
      wCo = 0.0;
    else if (value(courant) > 0.3)
      wCo = (0.7 - courant) / 0.4;
    // Angle blend between interface normal and face direction; the epsilon keeps the derivative
    // of (cos theta)^C finite where the interface is parallel to the face direction.
    using std::pow;
    using std::sqrt;
    const S cosTheta = sqrt(gd * gd / (g2 * d2 + 1e-30) + 1e-12);
    const S w = wCo * pow(cosTheta, angleExponent);
    return w * cf + (1.0 - w) * cD;
  }
};

} // namespace holdfast
