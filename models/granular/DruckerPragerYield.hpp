#pragma once
// Yield stress of a frictional-cohesive soil from its friction angle phi and cohesion C (thesis 3.1.2):
//   drucker-prager (3.7, 3.10, 3.11, used by the thesis): tau_y = 3 alpha_phi p + k_c,
//      alpha_phi = tan(phi)/sqrt(9 + 12 tan^2 phi),  k_c = 3 C/sqrt(9 + 12 tan^2 phi);
//   larese (3.14): tau_y = tan(phi) p + C;   ulrich (3.15): tau_y = sin(phi) p + C cos(phi).
// p is the gauge pressure: suction (p < 0) would make tau_y negative, so tau_y is clipped at zero by a
// softplus of width w, w log(1 + exp(tau/w)), which keeps the Jacobian smooth (w = 0: a hard clip).
#include "holdfast/AD.hpp"
#include <cmath>

namespace holdfast {

enum class YieldCriterion { DruckerPrager, Larese, Ulrich };
inline const char *const kYieldCriterionNames[] = {"drucker-prager", "larese", "ulrich"};

struct DruckerPragerYield {
  YieldCriterion criterion = YieldCriterion::DruckerPrager;
  double frictionAngle = 30; // phi [degrees]
  double cohesion = 0;       // C [Pa]
  double clipWidth = 1;      // w of the smooth clip at zero [Pa]

  double pressureCoefficient() const { // d tau_y / dp [-]
    const double t = std::tan(radians());
    switch (criterion) {
    case YieldCriterion::Larese:
      return t;
    case YieldCriterion::Ulrich:
      return std::sin(radians());
    default:
      return 3 * t / std::sqrt(9 + 12 * t * t);
    }
  }
  double cohesionTerm() const { // tau_y at p = 0 [Pa]
    const double t = std::tan(radians());
    switch (criterion) {
    case YieldCriterion::Larese:
      return cohesion;
    case YieldCriterion::Ulrich:
      return cohesion * std::cos(radians());
    default:
      return 3 * cohesion / std::sqrt(9 + 12 * t * t);
    }
  }
  template <class S> S yieldStress(const S &p) const {
    const S tau = pressureCoefficient() * p + cohesionTerm();
    if (clipWidth <= 0) return value(tau) > 0 ? tau : S(0.0);
    using std::exp;
    using std::log;
    const S z = tau / clipWidth; // stable softplus: tau + w log(1 + e^{-tau/w}) for tau > 0
    return value(z) > 0 ? S(tau + clipWidth * log(1.0 + exp(-z))) : S(clipWidth * log(1.0 + exp(z)));
  }

private:
  double radians() const { return frictionAngle * M_PI / 180.0; }
};

} // namespace holdfast
