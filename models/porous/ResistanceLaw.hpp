#pragma once
// Resistance laws of the rigid skeleton (thesis Table 2.1, as reconstructed in the ch. 2 digest):
// the linear (Darcy) coefficient A~ [1/s] and quadratic (Forchheimer) coefficient B~ [1/m] of
//   f^R / rho = -(A~ + B~ |v^|) v^ ,
// from the porosity n, grain diameter D50 and the empirical constants of each law, or given directly.
#include <string>

namespace holdfast {

enum class ResistanceLaw { Coefficients, HydraulicGradient, Darcy, Forchheimer, Ergun, Engelund, VanGent };
inline const char *const kResistanceLawNames[] = {
    "coefficients", "hydraulic-gradient", "darcy", "forchheimer", "ergun", "engelund", "van-gent"};
constexpr int kNumResistanceLaws = 7;

struct ResistanceParameters {
  ResistanceLaw law = ResistanceLaw::Coefficients;
  double linear = 0, quadratic = 0;      // A~ [1/s], B~ [1/m] (law "coefficients")
  double hydraulicA = 0, hydraulicB = 0; // A* [s/m], B* [s^2/m^2] of i = A* v + B* v^2
  double d50 = 0;                        // mean grain diameter [m]
  double alpha = 0, beta = 0;            // empirical constants [-]
  double permeability = 0;               // intrinsic permeability k [m^2] (Darcy, Forchheimer)
  double formDrag = 0;                   // Forchheimer form-drag constant c_F [-]
  double keuleganCarpenter = 0;          // KC of van Gent's oscillatory term, 0: steady flow [-]
};

struct ResistanceCoefficients {
  double linear = 0, quadratic = 0; // A~ [1/s], B~ [1/m]
};

// nu: kinematic viscosity of the pore fluid [m^2/s]; g: gravity magnitude for the hydraulic gradient.
ResistanceCoefficients Resistance(const ResistanceParameters &p, double porosity, double nu, double g);

// Empty when the parameters suit the law, otherwise what is missing or out of range.
std::string CheckResistance(const ResistanceParameters &p);

} // namespace holdfast
