#pragma once
// Apparent viscosity of a rigid-perfectly-plastic material, mu^S = tau_y / lambda_dot (3.20), bounded as
// the plastic strain rate lambda_dot -> 0 (thesis 3.1.4):
//   papanastasiou (3.22, used by the thesis): mu^S = mu_min + tau_y (1 - exp(-m_c lambda_dot))/lambda_dot,
//      which tends to mu_min + m_c tau_y at rest; written as mu_min + m_c tau_y f(m_c lambda_dot) with
//      f(x) = (1 - e^-x)/x and its series below x = 1e-3, so the AD derivative has no 0/0;
//   clipping (3.21, Ulrich): mu^S = max(min(tau_y/lambda_dot, mu_max), mu_min), not differentiable at
//      the kinks.
#include "holdfast/AD.hpp"
#include <algorithm>
#include <cmath>

namespace holdfast {

enum class Regularisation { Papanastasiou, Clipping };
inline const char *const kRegularisationNames[] = {"papanastasiou", "clipping"};

struct RegularisedViscosity {
  Regularisation form = Regularisation::Papanastasiou;
  double mc = 1e5;            // m_c [s]
  double viscosityMin = 1e-3; // mu_min [Pa s]
  double viscosityMax = 1e9;  // mu_max of the clipping form [Pa s]

  template <class S> S viscosity(const S &tauY, const S &lambdaDot) const {
    return viscosity(tauY, lambdaDot, mc);
  }
  // ... with another m_c (a continuation)
  template <class S> S viscosity(const S &tauY, const S &lambdaDot, double mcValue) const {
    if (form == Regularisation::Clipping) {
      if (value(lambdaDot) * viscosityMax <= value(tauY)) return S(viscosityMax);
      const S mu = tauY / lambdaDot;
      return value(mu) < viscosityMin ? S(viscosityMin) : mu;
    }
    return viscosityMin + mcValue * tauY * relaxation(S(mcValue * lambdaDot));
  }

private:
  template <class S> static S relaxation(const S &x) { // (1 - e^-x)/x
    // below 1e-3 the series (truncated at x^4: error x^5/720 < 2e-18) instead of the cancelling quotient
    if (value(x) < 1e-3) return 1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x / 120.0)));
    using std::exp;
    return (1.0 - exp(-x)) / x;
  }
};

} // namespace holdfast
