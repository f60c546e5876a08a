#include "models/porous/ResistanceLaw.hpp"
#include <cmath>

namespace holdfast {

ResistanceCoefficients Resistance(const ResistanceParameters &p, double n, double nu, double g) {
  const double s = 1.0 - n, D = p.d50;
  // Ergun's form, shared by van Gent (Larese, De Lemos, Hsu).
  const double ergunLinear = p.alpha * nu * s * s / (n * n * D * D);
  const double ergunQuadratic = p.beta * s / (n * n * D);
  switch (p.law) {
  case ResistanceLaw::Coefficients:
    return {p.linear, p.quadratic};
  case ResistanceLaw::HydraulicGradient: // A~ = n g A*, B~ = n g B* (thesis 2.3.1)
    return {n * g * p.hydraulicA, n * g * p.hydraulicB};
  case ResistanceLaw::Darcy: // Uzuoka: mu n / (rho k)
    return {nu * n / p.permeability, 0.0};
  case ResistanceLaw::Forchheimer: // De Lemos: c_F n / sqrt(k)
    return {nu * n / p.permeability, p.formDrag * n / std::sqrt(p.permeability)};
  case ResistanceLaw::Ergun:
    return {ergunLinear, ergunQuadratic};
  case ResistanceLaw::Engelund: // del Jesus: alpha nu (1-n)^3 / (n D^2)
    return {p.alpha * nu * s * s * s / (n * D * D), ergunQuadratic};
  case ResistanceLaw::VanGent: // Liu et al.: the quadratic term grows by 1 + 7.5/KC in oscillatory flow
    return {ergunLinear, ergunQuadratic * (p.keuleganCarpenter > 0 ? 1.0 + 7.5 / p.keuleganCarpenter : 1.0)};
  }
  return {};
}

std::string CheckResistance(const ResistanceParameters &p) {
  switch (p.law) {
  case ResistanceLaw::Coefficients:
    return p.linear >= 0 && p.quadratic >= 0 ? "" : "the coefficients A~ and B~ must be >= 0";
  case ResistanceLaw::HydraulicGradient:
    return p.hydraulicA >= 0 && p.hydraulicB >= 0 ? "" : "A* and B* must be >= 0";
  case ResistanceLaw::Darcy:
    return p.permeability > 0 ? "" : "the Darcy law needs a permeability > 0 [m^2]";
  case ResistanceLaw::Forchheimer:
    return p.permeability > 0 && p.formDrag >= 0
               ? ""
               : "the Forchheimer law needs a permeability > 0 and c_F >= 0";
  case ResistanceLaw::Ergun:
  case ResistanceLaw::Engelund:
  case ResistanceLaw::VanGent:
    return p.d50 > 0 && p.alpha >= 0 && p.beta >= 0 && p.keuleganCarpenter >= 0
               ? ""
               : "this law needs a grain diameter D50 > 0 [m] and alpha, beta, KC >= 0";
  }
  return "unknown law";
}

} // namespace holdfast
