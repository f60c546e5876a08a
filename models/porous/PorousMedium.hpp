#pragma once
// Rigid porous material in the flow (thesis ch. 2): the porosity field n(x) with its resistance
// coefficients, and the formulation that decides how n enters the equations:
//   F1 (Darcy velocity v^, eqs. 2.29-2.31): transient / n, convection / n_f^2, diffusion / n_f;
//   F2 (fluid velocity v^F = v^/n, 2.47-2.53 with n_Pf = n_f): plain Navier-Stokes in v^F, continuity
//      and Rhie-Chow flux times n_f;
//   F3 (simplified, 2.54-2.57): plain Navier-Stokes in v^.
// The resistance is -(rho/n)(A~ + B~|v^|) v^ - (rho/n) C~ dv^/dt in all three, written in each one's
// velocity; the added mass C~ (2.17) becomes a factor on the transient term.
// Outside every zone n = 1 and there is no resistance, so clear fluid is the special case.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "models/flow/MomentumScales.hpp"
#include "models/porous/PorousZone.hpp"
#include <petscsys.h>
#include <string>
#include <vector>

namespace holdfast {

enum class PorousFormulation { None, DarcyVelocity, FluidVelocity, Simplified };
inline const char *const kPorousFormulationNames[] = {"none", "f1", "f2", "f3"};

// Water-fraction transport: the thesis' (2.46) d(c)/dt + div(c v^/n_f) = 0, or the conservative
// d(n c)/dt + div(c v^) = 0 that keeps the water volume int n c dV exactly.
enum class PorousFractionForm { Conservative, Thesis };
inline const char *const kPorousFractionFormNames[] = {"conservative", "thesis"};

struct PorousMaterial {
  double porosity = 1, linear = 0, quadratic = 0; // n [-], A~ [1/s], B~ [1/m]
  double addedMass = 0;                           // C~ [-]
};

class PorousMedium {
public:
  // Reads -porous_* and -porous_zone<k>_* (k = 0..kMaxZones-1); nu is the pore fluid's kinematic
  // viscosity [m^2/s] used by the grain-based laws, g the gravity magnitude [m/s^2], regions the
  // mesh's named regions (for zones given as a Gmsh volume region).
  PetscErrorCode create(MPI_Comm comm, int dim, double nu, double g, const std::vector<std::string> &regions);
  static constexpr int kMaxZones = 8;

  bool active() const { return formulation_ != PorousFormulation::None; }
  // Error unless every zone given as a region holds cells (a boundary region, or a box mesh, holds none).
  PetscErrorCode checkRegions(MPI_Comm comm, const std::vector<CellGeom> &cells,
                              const std::vector<std::string> &regions) const;

  // Material of a cell: zones blended over the smoothing width, later zones on top of earlier ones.
  PorousMaterial at(const CellGeom &cell) const;
  // Porosity of a face between cells of porosity nL and nR (linear interpolation, thesis 2.3).
  static double face(double nL, double nR, double lambda) { return (1 - lambda) * nL + lambda * nR; }

  // transient, and cell estimates of the others (inline: every face asks for both cells')
  MomentumScales cellScales(const PorousMaterial &m) const {
    const double n = m.porosity;
    const double added = addedMassScale(m); // rho C~/n dv^/dt in the stored velocity (F2: v^ = n v^F)
    if (formulation_ != PorousFormulation::DarcyVelocity) return {1.0 + added, 1.0, 1.0};
    return {1.0 / n + added, 1.0 / (n * n), 1.0 / n};
  }
  // The added mass' part of the transient factor: it multiplies rho dv/dt only, not v d(rho)/dt.
  double addedMassScale(const PorousMaterial &m) const {
    return formulation_ == PorousFormulation::FluidVelocity ? m.addedMass : m.addedMass / m.porosity;
  }
  MomentumScales faceScales(double nf) const { // convection and diffusion at a face
    switch (formulation_) {
    case PorousFormulation::DarcyVelocity: // mass flux rho v^.A / n_f carrying v^/n_f; mu grad(v^/n)
      return {1.0, 1.0 / (nf * nf), 1.0 / nf};
    case PorousFormulation::FluidVelocity: // mass flux rho v^F.A = rho (Darcy flux) / n_f
      return {1.0, 1.0 / nf, 1.0};
    default:
      return {};
    }
  }
  double continuityScale(double nf) const {
    return formulation_ == PorousFormulation::FluidVelocity ? nf : 1.0;
  }
  // Velocity the formulation stores, from a superficial (Darcy) velocity: v^F = v^/n under F2.
  double fromSuperficial(double n) const {
    return formulation_ == PorousFormulation::FluidVelocity ? 1.0 / n : 1.0;
  }
  // Interstitial (pore) velocity from the stored one.
  double toInterstitial(double n) const {
    return formulation_ == PorousFormulation::FluidVelocity ? 1.0 : 1.0 / n;
  }
  double fractionStorage(double n) const {
    return fractionForm_ == PorousFractionForm::Conservative ? n : 1.0;
  }
  double fractionFluxScale(double nf) const {
    return fractionForm_ == PorousFractionForm::Conservative ? 1.0 : 1.0 / nf;
  }

  // Resistance per unit density and stored velocity, kappa [1/s]: force = -rho kappa u.
  // |u| is smoothed (|u|_eps) so that the Jacobian exists at rest.
  template <class S> S resistance(const PorousMaterial &m, const S *u, int dim) const {
    if (m.linear == 0 && m.quadratic == 0) return S(0.0);
    S u2 = 0.0;
    for (int k = 0; k < dim; ++k) u2 += u[k] * u[k];
    using std::sqrt;
    const S speed = sqrt(u2 + 1e-20);
    if (formulation_ == PorousFormulation::FluidVelocity) return m.linear + m.porosity * m.quadratic * speed;
    return (m.linear + m.quadratic * speed) / m.porosity;
  }

private:
  PorousFormulation formulation_ = PorousFormulation::None;
  PorousFractionForm fractionForm_ = PorousFractionForm::Conservative;
  double smoothing_ = 0; // width of the linear porosity ramp across zone boundaries [m]
  int dim_ = 2;
  std::vector<PorousZone> zones_;
};

} // namespace holdfast
