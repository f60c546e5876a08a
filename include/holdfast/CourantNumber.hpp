#pragma once
// The Courant number of a cell for the adaptive time step, in one of two measures.
#include "holdfast/Mesh.hpp"

namespace holdfast {

enum class CourantMeasure {
  // |v| dt sum_f A_f / (2 V): the face Courant number of a velocity pointing across every face at once, a
  // bound over the velocity's direction (on a square cell, twice the flux measure of a velocity along an
  // axis)
  Speed,
  // dt sum_f |v . n_f| A_f / (2 V): the cell's outflow in a step over its volume, the textbook measure and
  // OpenFOAM's (with the cell's velocity where OpenFOAM takes the faces' fluxes)
  FaceFlux,
};

double CellCourant(CourantMeasure measure, const Mesh &mesh, PetscInt cell, const double *v, double dt);

} // namespace holdfast
