#pragma once
// Boundary conditions of the mixture flow, bound to mesh regions by name (-bc_<region>_type ...).
// boundaryState() gives the state "seen" at the face centre; every term uses it, so a condition is
// written once for gradients, fluxes and the Jacobian.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include <string>

namespace holdfast {

enum class BoundaryKind { Wall, Slip, Inlet, Outlet, Symmetry };
inline const char *const kBoundaryKindNames[] = {"wall", "slip", "inlet", "outlet", "symmetry"};

struct BoundaryCondition {
  std::string region;
  BoundaryKind kind = BoundaryKind::Wall;
  double velocity[3] = {0, 0, 0}; // wall (tangential: moving lid) or inlet velocity [m/s]
  double pressure = 0;            // outlet pressure [Pa]
  double water = 0;               // water fraction entering through an inlet or outlet [-]
  bool exactVelocity = false;     // velocity from the manufactured solution (verification)

  bool fixesPressure() const { return kind == BoundaryKind::Outlet; }
  bool hasFlux() const { return kind == BoundaryKind::Inlet || kind == BoundaryKind::Outlet; }
};

} // namespace holdfast
