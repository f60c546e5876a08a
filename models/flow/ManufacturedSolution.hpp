#pragma once
// Manufactured solutions for verification: a divergence-free Taylor-Green-like velocity, a smooth
// pressure and a variable viscosity mu(x). The momentum source is computed from the exact fields by
// nested forward AD, so no hand-derived formula can be wrong.
namespace holdfast {

struct ManufacturedSolution {
  bool active = false;
  bool unsteady = false;
  double density = 1.0;   // [kg/m^3]
  double viscosity = 0.1; // base viscosity mu0 [Pa s]; mu = mu0 (1 + 0.5 sin(pi x) sin(pi y))

  // Exact velocity (dim comps) and pressure at x, t.
  void exact(const double *x, double t, int dim, double *u, double *p) const;
  double viscosityAt(const double *x) const;
  // Momentum source f such that the exact fields satisfy rho Du/Dt = div(tau) - grad p + f [N/m^3].
  void momentumSource(const double *x, double t, int dim, double *f) const;
};

} // namespace holdfast
