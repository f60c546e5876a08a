#include "holdfast/CourantNumber.hpp"
#include <cmath>

namespace holdfast {

double CellCourant(CourantMeasure measure, const Mesh &mesh, PetscInt cell, const double *v, double dt) {
  const CellGeom &c = mesh.cells[cell];
  double sum = 0; // sum_f A_f times the speed across f
  if (measure == CourantMeasure::Speed) {
    double v2 = 0;
    for (int k = 0; k < mesh.dim; ++k) v2 += v[k] * v[k];
    sum = std::sqrt(v2) * c.sumArea;
  } else
    for (int id : mesh.cellFaces[cell]) {
      const FaceGeom &f = mesh.faces[id];
      double vn = 0;
      for (int k = 0; k < mesh.dim; ++k) vn += v[k] * f.n[k];
      sum += std::fabs(vn) * f.area;
    }
  return dt * 0.5 * sum / c.volume;
}

} // namespace holdfast
