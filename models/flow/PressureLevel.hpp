#pragma once
// The level of a pressure that no boundary fixes (-flow_pressure_level):
//   pin:  the pressure of one cell is zero (its continuity row is replaced by that condition);
//   mean: the zero-mean condition sum_c w_c p_c = 0 with a Lagrange multiplier lambda, a global unknown
//         that enters every continuity row as lambda w_c, w_c = V_c / V_mean.
// The continuity rows sum to the net boundary flux, zero in a closed domain, so lambda = 0 at the
// solution: the velocity is the pinned run's and the pressure the pinned one shifted to zero mean. The
// constraint row is scaled like a continuity row, D sum(A/|d|) with D ~ dt/rho.
#include "holdfast/Geometry.hpp"

namespace holdfast {

enum class PressureLevelKind { Pin, Mean, Boundary };
inline const char *const kPressureLevelNames[] = {"pin", "mean", "boundary"};

struct PressureLevel {
  PressureLevelKind kind = PressureLevelKind::Boundary;
  double meanVolume = 1; // V_mean, the mean cell volume [m^3]
  double rhoRef = 1;     // density of the continuity scale [kg/m^3]
  int dim = 2;

  double weight(const CellGeom &c) const { return c.volume / meanVolume; }
  // The multiplier's part of a cell's continuity row.
  template <class S> S continuity(const CellGeom &c, const S &lambda) const { return lambda * weight(c); }
  // A cell's part of the constraint row.
  template <class S> S constraint(const CellGeom &c, const S &p, double dt) const {
    return p * (weight(c) * 2 * dim * dt / rhoRef);
  }
  // The gauge row of the pinned cell.
  template <class S> S pin(const CellGeom &c, const S &p, double dt) const {
    return p * (c.sumAreaOverDist * dt / rhoRef);
  }
};

} // namespace holdfast
