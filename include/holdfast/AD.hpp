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

// Two derivative types, chosen per problem by the number of derivatives its largest local stencil
// needs (a face sees both cells' values and every gradient; a cell's gradients see it and its
// neighbours): ADReal keeps up to kMaxDerivatives on the stack, which covers every 2D scene and the 3D
// single- and two-phase ones; ADRealWide has no limit and allocates, for the rest (3D granular with the
// displacement and the elliptic solid velocity: 94 derivatives a face).
constexpr int kMaxDerivatives = 64;
using ADReal = Sacado::Fad::SLFad<double, kMaxDerivatives>;
using ADRealWide = Sacado::Fad::DFad<double>;

inline double value(double x) {
  return x;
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
