#pragma once
// Mixture rules of the thesis (2.3), (2.18), (3.36), (3.52): rho = rho_L + h(c) (rho_H - rho_L), likewise
// mu, for a heavy phase (water, or soil under -holdfast_physics granular) of fraction c and a light one
// (air); h is linear or the arctan blend. With no phase fraction the fluid is a single
// constant-property phase (c is ignored).
#include "models/flow/PropertyInterpolation.hpp"

namespace holdfast {

struct MixtureProperties {
  bool twoPhase = false;
  double densityHeavy = 1000, densityLight = 1.2;      // [kg/m^3]
  double viscosityHeavy = 1e-3, viscosityLight = 1e-5; // [Pa s]
  double density = 1, viscosity = 1e-2;                // single phase [kg/m^3], [Pa s]
  PropertyInterpolation interpolation;

  template <class S> S rho(const S &c) const {
    return twoPhase ? S(densityLight + interpolation.weight(c) * (densityHeavy - densityLight)) : S(density);
  }
  // Viscosity with a given heavy-phase viscosity (a granular rheology's, for one).
  template <class S> S mu(const S &c, const S &heavy) const {
    return twoPhase ? S(viscosityLight + interpolation.weight(c) * (heavy - viscosityLight)) : S(viscosity);
  }
  template <class S> S mu(const S &c) const { return mu(c, S(viscosityHeavy)); }
  template <class S> S drhodc(const S &c) const {
    return twoPhase ? S(interpolation.slope(c) * (densityHeavy - densityLight)) : S(0.0);
  }
};

} // namespace holdfast
