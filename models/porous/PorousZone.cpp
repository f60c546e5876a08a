#include "models/porous/PorousZone.hpp"
#include <algorithm>
#include <cmath>

namespace holdfast {

double PorousZone::signedDistance(const double *x, int dim) const {
  if (shape == Box) {
    double inside = 1e300, outside2 = 0;
    for (int k = 0; k < dim; ++k) {
      const double lo = x[k] - box[2 * k], hi = box[2 * k + 1] - x[k];
      inside = std::min(inside, std::min(lo, hi));
      const double gap = std::max(0.0, std::max(-lo, -hi));
      outside2 += gap * gap;
    }
    return inside >= 0 ? inside : -std::sqrt(outside2);
  }
  // Convex polygon of either orientation in the (x, vertical) plane: distance to each edge line,
  // inward positive.
  const double px = x[0], py = x[dim - 1];
  const size_t nv = vertices.size() / 2;
  double area2 = 0;
  for (size_t i = 0; i < nv; ++i) {
    const size_t j = (i + 1) % nv;
    area2 += vertices[2 * i] * vertices[2 * j + 1] - vertices[2 * j] * vertices[2 * i + 1];
  }
  const double orientation = area2 >= 0 ? 1.0 : -1.0;
  double d = 1e300;
  for (size_t i = 0; i < nv; ++i) {
    const size_t j = (i + 1) % nv;
    const double ex = vertices[2 * j] - vertices[2 * i], ey = vertices[2 * j + 1] - vertices[2 * i + 1];
    const double len = std::hypot(ex, ey);
    const double cross = ex * (py - vertices[2 * i + 1]) - ey * (px - vertices[2 * i]);
    d = std::min(d, orientation * cross / len);
  }
  return d;
}

} // namespace holdfast
