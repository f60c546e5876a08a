#pragma once
// Rhie-Chow face volume flux (thesis App. A.3, eq. A.8), in balanced-force form:
//   F = A [ u_f.n - D_f ( delta_f/|d| - B_f.d/|d| ) ],
// delta_f the balanced face difference of pressure and gravity, B_f the interpolated cell
// reconstruction of grad p - rho g. D = V/a_P with the cell's momentum diagonal a_P: transient
// rho V/dt (the thesis' implicit Euler coefficient), viscous mu sum(A/|d|) and convective
// rho |u| sum(A)/2, each with the factor a porous formulation puts on its term, plus the porous
// resistance rho kappa, so that a porosity jump creates no spurious flux. D depends only on the cell's
// own state, which keeps the stencil compact.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "models/flow/MomentumScales.hpp"

namespace holdfast {

struct RhieChowFlux {
  bool transient = true; // include rho/dt in the momentum diagonal
  // Face coefficient from the cells' D: their linear interpolation, or the inverse of the interpolated
  // diagonals 1/((1 - lambda)/D_L + lambda/D_R). Next to a nearly rigid cell the second keeps D_f as
  // small as the rigid side's, so a pressure jump against it drives no spurious flux into the light side.
  bool harmonic = false;

  template <class S> S faceCoefficient(const S &DL, const S &DR, double lambda) const {
    if (!harmonic || value(DL) <= 0 || value(DR) <= 0) return (1.0 - lambda) * DL + lambda * DR;
    return 1.0 / ((1.0 - lambda) / DL + lambda / DR);
  }

  template <class S>
  S coefficient(const CellGeom &c, const S *u, int dim, const S &rho, const S &mu, double dt,
                const MomentumScales &scale = {}, const S &resistance = S(0.0)) const {
    S speed2 = 0.0;
    for (int k = 0; k < dim; ++k) speed2 += u[k] * u[k];
    using std::sqrt;
    const S speed = sqrt(speed2 + 1e-24);
    S a = scale.diffusion * mu * c.sumAreaOverDist / c.volume +
          scale.convection * rho * speed * (0.5 * c.sumArea / c.volume) + rho * resistance;
    if (transient) a += scale.transient * rho / dt;
    return 1.0 / a;
  }

  // un: interpolated normal velocity; D: face coefficient; delta: balanced difference;
  // Bd: interpolated reconstruction projected on d; dist = |d|.
  template <class S>
  S flux(double area, const S &un, const S &D, const S &delta, const S &Bd, double dist) const {
    return area * (un - D * (delta / dist - Bd));
  }
};

} // namespace holdfast
