#pragma once
// Forward-mode automatic differentiation used for every Jacobian in holdfast.
// Kernels are templates on the scalar type S; S = double gives the residual, S = ADReal the
// derivatives of exactly the same code.
#include <Sacado_No_Kokkos.hpp>
#include <cmath>

namespace holdfast {

// Largest local stencil differentiated at once: a face sees both cells' values and the
// gradients of every quantity (3D, 5 fields, 6 gradient quantities: 2 * (5 + 18) = 46).
constexpr int kMaxDerivatives = 64;
using ADReal = Sacado::Fad::SLFad<double, kMaxDerivatives>;

inline double value(double x) {
  return x;
}
inline double value(const ADReal &x) {
  return x.val();
}

// |x| smoothed near zero so that its derivative exists everywhere.
template <class S> S smoothAbs(const S &x, double eps) {
  using std::sqrt;
  return sqrt(x * x + eps * eps);
}

} // namespace holdfast
