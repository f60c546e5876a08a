#include "models/flow/ManufacturedSolution.hpp"
#include <Sacado_No_Kokkos.hpp>
#include <cmath>

namespace holdfast {
namespace {

template <class S> S timeFactor(const S &t, bool unsteady) {
  using std::sin;
  return unsteady ? S(1.0 + 0.5 * sin(M_PI * t)) : S(1.0);
}

// Fields as templates of (x, y, t) so they can be differentiated twice.
template <class S> void fields(const S &x, const S &y, const S &t, bool unsteady, S &u, S &v, S &p) {
  using std::cos;
  using std::sin;
  const S g = timeFactor(t, unsteady);
  u = g * sin(M_PI * x) * cos(M_PI * y);
  v = -g * cos(M_PI * x) * sin(M_PI * y);
  p = g * cos(M_PI * x) * sin(M_PI * y);
}

template <class S> S viscosityField(const S &x, const S &y, double mu0) {
  using std::sin;
  return mu0 * (1.0 + 0.5 * sin(M_PI * x) * sin(M_PI * y));
}

} // namespace

void ManufacturedSolution::exact(const double *x, double t, int dim, double *u, double *p) const {
  double uu, vv, pp;
  fields<double>(x[0], x[1], t, unsteady, uu, vv, pp);
  u[0] = uu;
  u[1] = vv;
  if (dim == 3) u[2] = 0.0;
  *p = pp;
}

double ManufacturedSolution::viscosityAt(const double *x) const {
  return viscosityField<double>(x[0], x[1], viscosity);
}

void ManufacturedSolution::momentumSource(const double *x, double t, int dim, double *f) const {
  using In = Sacado::Fad::SFad<double, 3>;
  using Out = Sacado::Fad::SFad<In, 3>;
  Out X(3, 0, In(3, 0, x[0])), Y(3, 1, In(3, 1, x[1])), T(3, 2, In(3, 2, t));
  Out U[2], P, MU = viscosityField<Out>(X, Y, viscosity);
  fields<Out>(X, Y, T, unsteady, U[0], U[1], P);
  for (int i = 0; i < 2; ++i) {
    const double dudt = U[i].dx(2).val();
    double convection = 0, diffusion = 0;
    for (int j = 0; j < 2; ++j) {
      // div(u_i u) = u_j d_j u_i + u_i d_j u_j
      convection += U[j].val().val() * U[i].dx(j).val() + U[i].val().val() * U[j].dx(j).val();
      // d_j [mu (d_j u_i + d_i u_j)]
      diffusion += MU.dx(j).val() * (U[i].dx(j).val() + U[j].dx(i).val()) +
                   MU.val().val() * (U[i].dx(j).dx(j) + U[j].dx(i).dx(j));
    }
    f[i] = density * (dudt + convection) - diffusion + P.dx(i).val();
  }
  if (dim == 3) f[2] = 0.0;
}

} // namespace holdfast
