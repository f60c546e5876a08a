#pragma once
// Weight of the left cell as donor of a face flux F. A hard switch (F >= 0) is a kink exactly where
// the flux reverses; at a water/air face the upwind density jumps 1000:1 there and Newton stalls on
// the kink. A tanh of width F_eps = A * velocityScale makes the switch smooth; the face value stays a
// convex combination of two bounded values, so boundedness and conservation are untouched.
#include "holdfast/AD.hpp"
#include <cmath>

namespace holdfast {

struct UpwindWeight {
  double velocityScale = 0; // [m/s]; 0: hard switch (measured best on the column collapse)

  template <class S> S left(const S &F, double area) const {
    if (velocityScale <= 0) return S(value(F) >= 0 ? 1.0 : 0.0);
    using std::tanh;
    return 0.5 * (1.0 + tanh(F / (area * velocityScale)));
  }
};

} // namespace holdfast
