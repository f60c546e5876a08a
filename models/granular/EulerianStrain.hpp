#pragma once
// Strain of the Eulerian displacement u (x = X + u), thesis 3.1.5: F = I - grad u maps current to
// reference line elements (3.28), G = F^-1, b = G G^T the left Cauchy-Green tensor. Two Almansi strains:
//   the thesis' (3.23)  e = (I - G G^T)/2 = (I - b)/2, whose norm (3.35) draws its failure lines;
//   the textbook one    e = (I - F^T F)/2 = (I - b^-1)/2.
// To first order they are -sym(grad u) and +sym(grad u): their norms agree for small strains only; both
// are written out. In 2D the out-of-plane direction is unstrained (plane strain). det F = 1 for an
// incompressible motion; where F is singular (det F = 0, no reference map) both norms are -1.
#include <cmath>

namespace holdfast {

struct EulerianStrain {
  double b[3][3] = {};     // G G^T
  double detF = 1;         // det(I - grad u)
  double thesisNorm = 0;   // |(I - b)/2|
  double textbookNorm = 0; // |(I - F^T F)/2|

  // gradU[i*dim + k] = d u_i / d x_k.
  EulerianStrain(const double *gradU, int dim) {
    double F[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) F[i][k] = (i == k) - (i < dim && k < dim ? gradU[i * dim + k] : 0.0);
    detF = F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1]) -
           F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0]) +
           F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]);
    if (std::fabs(detF) < 1e-300) {
      thesisNorm = -1;
      textbookNorm = -1;
      return;
    }
    double G[3][3]; // cofactors over the determinant
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        const int i1 = (k + 1) % 3, i2 = (k + 2) % 3, k1 = (i + 1) % 3, k2 = (i + 2) % 3;
        G[i][k] = (F[i1][k1] * F[i2][k2] - F[i1][k2] * F[i2][k1]) / detF;
      }
    double s1 = 0, s2 = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double gg = 0, ff = 0;
        for (int k = 0; k < 3; ++k) {
          gg += G[i][k] * G[j][k];
          ff += F[k][i] * F[k][j];
        }
        b[i][j] = gg;
        const double e1 = 0.5 * ((i == j) - gg), e2 = 0.5 * ((i == j) - ff);
        s1 += e1 * e1;
        s2 += e2 * e2;
      }
    thesisNorm = std::sqrt(s1);
    textbookNorm = std::sqrt(s2);
  }
};

} // namespace holdfast
