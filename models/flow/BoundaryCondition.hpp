#pragma once
// Boundary conditions of the mixture flow, bound to mesh regions by name (-bc_<region>_type ...).
// boundaryState() gives the state "seen" at the face centre; every term uses it, so a condition is
// written once for gradients, fluxes and the Jacobian.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include <petscsys.h>
#include <string>
#include <vector>

namespace holdfast {

// outlet: prescribed pressure; outflow: zero-gradient velocity with the pressure extrapolated
// hydrostatically, for an open boundary across a free surface (a fixed pressure there would drive
// the air column through it).
enum class BoundaryKind { Wall, Slip, Inlet, Outlet, Symmetry, Outflow };
inline const char *const kBoundaryKindNames[] = {"wall", "slip", "inlet", "outlet", "symmetry", "outflow"};
constexpr int kNumBoundaryKinds = 6;

struct BoundaryCondition {
  std::string region;
  BoundaryKind kind = BoundaryKind::Wall;
  double velocity[3] = {0, 0, 0}; // wall (tangential: moving lid) or inlet velocity [m/s]
  double pressure = 0;            // outlet pressure at pressureOrigin [Pa]
  // An outlet beside a resting fluid column (the air over a soil heap) needs its hydrostatic pressure,
  // p = pressure + pressureDensity g.(x - pressureOrigin): a uniform pressure there drives the column
  // through the boundary (2 m/s of air through the Bui collapse's side, carrying soil out with it).
  double pressureDensity = 0;           // [kg/m^3]
  double pressureOrigin[3] = {0, 0, 0}; // [m]
  double water = 0;                     // water fraction entering through an inlet or outlet [-]
  // Inflow through an outlet enters with its dynamic pressure taken from the outlet's: p - rho u_n^2 / 2
  // where u_n < 0 (OpenFOAM's totalPressure). With the static pressure alone an opening's corner sucks in
  // jets that nothing slows (the rolling hold's hatch: docs/rolling-hold.md).
  bool totalPressure = false;
  bool exactVelocity = false; // velocity from the manufactured solution (verification)

  bool fixesPressure() const { return kind == BoundaryKind::Outlet; }
  bool hasFlux() const {
    return kind == BoundaryKind::Inlet || kind == BoundaryKind::Outlet || kind == BoundaryKind::Outflow;
  }
};

// Reads -bc_<region>_* for every region of the mesh (walls where none is given), the same for every
// problem; an option that names no region is an error, since a typo would leave a wall where an inlet was
// meant. exactVelocity: walls and inlets take the manufactured solution's velocity (verification).
PetscErrorCode ReadBoundaryConditions(MPI_Comm comm, const std::vector<std::string> &regions, int dim,
                                      bool exactVelocity, std::vector<BoundaryCondition> *bcs);

} // namespace holdfast
