#pragma once
// Uniform gravity g in any direction as a potential, Phi = -g.x (BodyForce has why a potential). A fluid
// at rest in any gravity direction then has every balanced difference zero.
#include <cmath>

namespace holdfast {

struct GravityPotential {
  double g[3] = {0, 0, 0}; // [m/s^2]
  int dim = 2;

  // Phi(x + d) - Phi(x) [m^2/s^2]
  double difference(const double *d) const {
    double s = 0;
    for (int k = 0; k < dim; ++k) s += g[k] * d[k];
    return -s;
  }
  double magnitude() const {
    double s = 0;
    for (int k = 0; k < dim; ++k) s += g[k] * g[k];
    return std::sqrt(s);
  }
  // Height of x against gravity, -g.x/|g| (0 without gravity) [m]; the coordinate itself when gravity
  // lies along an axis.
  double height(const double *x) const {
    const int a = axis();
    if (a >= 0) return g[a] < 0 ? x[a] : -x[a];
    const double m = magnitude();
    return m > 0 ? difference(x) / m : 0.0;
  }
  // The axis gravity lies along, or -1 when it has components along several (or none).
  int axis() const {
    int a = -1;
    for (int k = 0; k < dim; ++k)
      if (g[k] != 0) {
        if (a >= 0) return -1;
        a = k;
      }
    return a;
  }
};

} // namespace holdfast
