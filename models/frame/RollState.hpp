#pragma once
// The roll of a hold about its rotation centre: angle, rate and acceleration, as the body force of the
// rolling frame reads them. A prescribed roll (thesis 6.8-6.10) gives them as functions of time; a hull
// whose roll is an unknown gives them from the global unknowns (of the scalar type S, seeded for AD).
#include <cmath>

namespace holdfast {

template <class S> struct RollState {
  S angle;        // theta [rad], counterclockwise in the x1-x2 plane
  S rate;         // omega = d theta/dt [rad/s]
  S acceleration; // d omega/dt [rad/s^2]
};

// alpha_R(t) = A_R sin(2 pi t / T_R) and its derivatives (6.8)-(6.10).
struct PrescribedRoll {
  double amplitude = 0; // A_R [rad]
  double period = 10;   // T_R [s]

  RollState<double> at(double t) const {
    const double w = 2 * M_PI / period, s = std::sin(w * t), c = std::cos(w * t);
    return {amplitude * s, w * amplitude * c, -w * w * amplitude * s};
  }
};

// Where a hold's roll comes from: prescribed in time, or the hull's global unknowns (the angle and rate,
// then the acceleration, from offset `hull` of the global block).
struct RollSource {
  PrescribedRoll prescribed;
  int hull = -1; // offset of theta, omega, d omega/dt among the globals, -1: the prescribed roll

  template <class S> RollState<S> at(const S *G, double t) const {
    if (hull >= 0) return {G[hull], G[hull + 1], G[hull + 2]};
    const RollState<double> r = prescribed.at(t);
    return {S(r.angle), S(r.rate), S(r.acceleration)};
  }
};

} // namespace holdfast
