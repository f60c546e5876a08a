#pragma once
// The body force per unit mass in a hold that rolls about the centre x_c (thesis 6.3.1), at a point x of
// the hold (r = x - x_c), in the hold's own coordinates, in one of two forms:
// - Literal, the thesis' (6.11): the moving-frame force of (6.7), gravity (0, -g) with the Euler and
//   centrifugal parts, all turned by R(+alpha):  b = R(alpha) (wdot r2 + w^2 r1, -g - wdot r1 + w^2 r2).
//   The thesis drops the Coriolis term.
// - NonInertial, the clean form of a frame turned by theta: gravity seen from the hold, R(-theta) (0, -g),
//   plus the Euler part -wdot e3 x r and the centrifugal part w^2 r, unturned. The Coriolis part
//   -2 w e3 x v reads the velocity and is a momentum term of its own (CoriolisTerm).
// The two differ beyond the inertial terms' turn: at the same angle their lateral gravity has opposite
// signs (the literal form's alpha is the non-inertial form's -theta).
#include "models/frame/RollState.hpp"
#include <cmath>

namespace holdfast {

enum class FrameForm { Literal, NonInertial };

// The Coriolis acceleration -2 omega e3 x v = 2 omega (v2, -v1) of a velocity v relative to the hold.
template <class S> void CoriolisAcceleration(const S &omega, const S *v, S *a) {
  a[0] = 2.0 * omega * v[1];
  a[1] = -2.0 * omega * v[0];
}

struct RollingFrameForce {
  FrameForm form = FrameForm::NonInertial;
  double gravity = 9.81;         // g [m/s^2]
  double centre[2] = {0.0, 0.0}; // rotation centre x_c [m]

  template <class S> void at(const double *x, const RollState<S> &roll, S *b) const {
    using std::cos;
    using std::sin;
    const double r1 = x[0] - centre[0], r2 = x[1] - centre[1];
    const S &w = roll.rate, &wdot = roll.acceleration;
    const S inertial1 = wdot * r2 + w * w * r1, inertial2 = -wdot * r1 + w * w * r2;
    const S ca = cos(roll.angle), sa = sin(roll.angle);
    if (form == FrameForm::Literal) {
      const S m2 = inertial2 - gravity;
      b[0] = ca * inertial1 - sa * m2;
      b[1] = sa * inertial1 + ca * m2;
    } else {
      b[0] = -gravity * sa + inertial1;
      b[1] = -gravity * ca + inertial2;
    }
  }
};

} // namespace holdfast
