#pragma once
// The roll of a ship's hull about its roll axis, one degree of freedom per metre of ship length (the
// thesis' 6-DoF body of 6.4, reduced to the 2D hold's plane):
//   I a + c omega + K sin(theta) - M_h - M_w sin(2 pi t / T_w) - M_hold = 0,   theta' = omega,  omega' = a,
// with I the empty hull's roll inertia, c a linear roll damping, K sin(theta) the moment of buoyancy and
// the hull's own weight, M_h a steady heeling moment (wind), M_w a wave roll moment and M_hold the moment
// of everything in the hold on the hull. The hull's data come from the loaded ship's (displacement Delta, GM,
// radius of gyration k) less what the hold carries (mass m, centre of gravity height z_c, inertia I_c about
// the axis):
//   I = Delta k^2 - I_c,   K = g (Delta GM - m (z_axis - z_c)),
// so that a hold whose contents move with it as a rigid body rolls as the loaded ship does, with the
// period 2 pi sqrt(Delta k^2 / (Delta g GM)).
#include <cmath>

namespace holdfast {

// What the hold carries at the start, about the roll axis.
struct HoldContents {
  double mass = 0;    // m [kg/m]
  double height = 0;  // z_c - z_axis: its centre of gravity relative to the axis [m]
  double inertia = 0; // I_c = int rho |x - x_axis|^2 dV [kg m^2/m]
};

struct HullRoll {
  double inertia = 0;        // I [kg m^2/m]
  double damping = 0;        // c [N m s/rad per m]
  double restoring = 0;      // K [N m/m]
  double heelingMoment = 0;  // M_h [N m/m]
  double waveMoment = 0;     // M_w [N m/m]
  double wavePeriod = 10;    // T_w [s]
  double scale = 1;          // the acceleration row's weight: 1 / (the loaded ship's inertia) [m/(kg m^2)]
  double centre[2] = {0, 0}; // the roll axis in the hold's coordinates [m]

  // I a + c omega + K sin(theta) - M_h - M_w sin(2 pi t / T_w), times the row's weight [rad/s^2]
  template <class S> S equation(const S &angle, const S &rate, const S &acceleration, double t) const {
    using std::sin;
    return scale * (inertia * acceleration + damping * rate + restoring * sin(angle) - heelingMoment -
                    waveMoment * std::sin(2 * M_PI * t / wavePeriod));
  }
};

} // namespace holdfast
