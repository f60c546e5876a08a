#pragma once
// How density and viscosity blend between the light phase (c = 0) and the heavy one (c = 1):
//   linear (thesis 3.36):  h(c) = c;
//   arctan (thesis 3.47-3.53, closed form of the ch. 3 digest):
//     s(c) = atan(N (c - M - 1/2))/pi + 1/2,  h(c) = s(c) - s(0) + c [1 - (s(1) - s(0))],
//   monotone with h(0) = 0, h(1) = 1, steepest at c = 1/2 + M. A property is light + h(c) (heavy - light).
// The arctan blend lets interface cells of a rigid soil act rigid (M < 0) instead of creeping.
#include "holdfast/AD.hpp"
#include <cmath>

namespace holdfast {

enum class InterpolationKind { Linear, Arctan };
inline const char *const kInterpolationNames[] = {"linear", "arctan"};

struct PropertyInterpolation {
  InterpolationKind kind = InterpolationKind::Linear;
  double steepness = 25; // N [-]
  double shift = 0;      // M [-]

  template <class S> S weight(const S &c) const {
    if (kind == InterpolationKind::Linear) return c;
    const double s0 = step(0.0), s1 = step(1.0);
    return step(c) - s0 + c * (1.0 - (s1 - s0));
  }
  template <class S> S slope(const S &c) const { // dh/dc
    if (kind == InterpolationKind::Linear) return S(1.0);
    const S z = steepness * (c - shift - 0.5);
    return steepness / (M_PI * (1.0 + z * z)) + 1.0 - (step(1.0) - step(0.0));
  }

private:
  template <class S> S step(const S &c) const {
    using std::atan;
    return atan(steepness * (c - shift - 0.5)) / M_PI + 0.5;
  }
};

} // namespace holdfast
