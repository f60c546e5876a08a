#pragma once
// Linear mixture rules of the thesis (2.3), (2.18): rho = c rho_W + (1 - c) rho_A, likewise mu.
// With no phase fraction the fluid is a single constant-property phase (c is ignored).
namespace holdfast {

struct MixtureProperties {
  bool twoPhase = false;
  double densityWater = 1000, densityAir = 1.2;      // [kg/m^3]
  double viscosityWater = 1e-3, viscosityAir = 1e-5; // [Pa s]
  double density = 1, viscosity = 1e-2;              // single phase [kg/m^3], [Pa s]

  template <class S> S rho(const S &c) const {
    return twoPhase ? S(c * densityWater + (1.0 - c) * densityAir) : S(density);
  }
  template <class S> S mu(const S &c) const {
    return twoPhase ? S(c * viscosityWater + (1.0 - c) * viscosityAir) : S(viscosity);
  }
  double drhodc() const { return twoPhase ? densityWater - densityAir : 0.0; }
};

} // namespace holdfast
