#pragma once
// The plastic strain rate of the rigid-plastic soil, lambda_dot = sqrt(2 eps:eps) with
// eps = (grad v + grad v^T)/2 (thesis 3.19); gradV[i*dim + k] = d v_i/d x_k. The floor is added in
// quadrature, so that the derivative exists at rest [1/s].
#include <cmath>

namespace holdfast {

template <class S> S PlasticStrainRate(const S *gradV, int dim, double floor) {
  S s = floor * floor;
  for (int i = 0; i < dim; ++i)
    for (int k = 0; k < dim; ++k) {
      const S e = 0.5 * (gradV[i * dim + k] + gradV[k * dim + i]);
      s += 2.0 * e * e;
    }
  using std::sqrt;
  return sqrt(s);
}

} // namespace holdfast
