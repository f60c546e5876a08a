#pragma once
// Forward-mode automatic differentiation used for every Jacobian in holdfast.
// Kernels are templates on the scalar type S; S = double gives the residual, S = ADReal the
// derivatives of exactly the same code.
// GCC 12 sees a use after free in the inlined deallocation of DFad's derivative array
// (Sacado_DynamicArrayTraits.hpp), a false positive of its own header code.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuse-after-free"
#include <Sacado_No_Kokkos.hpp>
#pragma GCC diagnostic pop
#include <cmath>

namespace holdfast {

// Three derivative types, chosen per problem by the number of derivatives its largest local stencil
// needs (a face sees both cells' values and every gradient; a cell's gradients see it and its
// neighbours). The two fixed-length ones live on the stack and compute all their derivatives in loops of
// compile-time length, which the compiler unrolls and vectorises: ADRealNarrow for the 2D single- and
// two-phase scenes (18-24 derivatives), ADReal for the 2D granular and hold scenes (30-34) and the 3D
// two-phase ones (40). ADRealWide has no limit and allocates, for the rest (3D granular with the
// displacement and the elliptic solid velocity: 94 derivatives a face).
constexpr int kNarrowDerivatives = 24, kMaxDerivatives = 40;
using ADRealNarrow = Sacado::Fad::SFad<double, kNarrowDerivatives>;
using ADReal = Sacado::Fad::SFad<double, kMaxDerivatives>;
using ADRealWide = Sacado::Fad::DFad<double>;

inline double value(double x) {
  return x;
}
inline double value(const ADRealNarrow &x) {
  return x.val();
}
inline double value(const ADReal &x) {
  return x.val();
}
inline double value(const ADRealWide &x) {
  return x.val();
}

// |x| smoothed near zero so that its derivative exists everywhere.
template <class S> S smoothAbs(const S &x, double eps) {
  using std::sqrt;
  return sqrt(x * x + eps * eps);
}

} // namespace holdfast
