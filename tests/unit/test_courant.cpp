// The adaptive step's two Courant measures on a box mesh of 0.1 x 0.05 m cells. The flux measure is
// dt (|u| / dx + |w| / dy), OpenFOAM's on such a cell; the speed measure |v| dt (1 / dx + 1 / dy) bounds
// it over the velocity's direction. Turned with the mesh, a velocity keeps its flux measure.
#include "holdfast/CourantNumber.hpp"
#include <gtest/gtest.h>
#include <cmath>

using namespace holdfast;

namespace {

void BoxMesh(Mesh *mesh, double degrees) {
  char opts[256];
  std::snprintf(opts, sizeof opts,
                "-dm_plex_box_faces 4,2 -dm_plex_box_upper 0.4,0.1 -holdfast_mesh_rotation %.17g", degrees);
  ASSERT_EQ(PetscOptionsClear(NULL), 0);
  ASSERT_EQ(PetscOptionsInsertString(NULL, opts), 0);
  ASSERT_EQ(CreateMesh(PETSC_COMM_SELF, mesh), 0);
}

TEST(CourantNumber, MeasuresOnRectangularCells) {
  Mesh mesh;
  BoxMesh(&mesh, 0);
  const double dt = 0.01, dx = 0.1, dy = 0.05, u = 2, w = -3;
  const double v[3] = {u, w, 0}, speed = std::sqrt(u * u + w * w);
  for (PetscInt c = 0; c < mesh.numOwned; ++c) {
    EXPECT_NEAR(CellCourant(CourantMeasure::FaceFlux, mesh, c, v, dt), dt * (u / dx - w / dy), 1e-12);
    EXPECT_NEAR(CellCourant(CourantMeasure::Speed, mesh, c, v, dt), speed * dt * (1 / dx + 1 / dy), 1e-12);
  }
  // along x the speed measure is 1 + dx / dy times the flux measure (twice on a square cell)
  const double along[3] = {u, 0, 0};
  EXPECT_NEAR(CellCourant(CourantMeasure::Speed, mesh, 0, along, dt) /
                  CellCourant(CourantMeasure::FaceFlux, mesh, 0, along, dt),
              1 + dx / dy, 1e-12);
}

TEST(CourantNumber, FluxMeasureTurnsWithTheMesh) {
  Mesh plain, turned;
  BoxMesh(&plain, 0);
  BoxMesh(&turned, 30);
  const double a = M_PI / 6, v[3] = {1.5, 0.7, 0}, dt = 0.02;
  const double vt[3] = {std::cos(a) * v[0] - std::sin(a) * v[1], std::sin(a) * v[0] + std::cos(a) * v[1], 0};
  ASSERT_EQ(plain.numOwned, turned.numOwned);
  for (PetscInt c = 0; c < plain.numOwned; ++c)
    EXPECT_NEAR(CellCourant(CourantMeasure::FaceFlux, turned, c, vt, dt),
                CellCourant(CourantMeasure::FaceFlux, plain, c, v, dt), 1e-12);
}

} // namespace
