// The cargo hold of thesis ch. 6 at rest (ch. 6 digest scene S1): wet nickel ore (phi = 0, C = 2.7 kPa,
// rho = 2050 kg/m^3) loaded flat to h = 4.977 m in cases/rolling-hold's hold, meshed at L/68, with the
// rolling frame at zero amplitude, for 2 s. On the hold's layered mesh the state at rest is a discrete
// equilibrium: the cargo stays at rest to round-off (measured 1e-9 m/s; asserted 1e-8, where S1 proposes
// 1e-4); the pressure on the bottom away from the hoppers is the cargo's and the air column's weight,
// rho g (h - y) + rho_air g (H - h), within S1's 1 % (measured 0.86 %: the arctan rule weighs the
// interface row's c = 0.35 as 0.26 of the cargo's density, a row's deficit that shrinks with the mesh); and
// the cargo's volume holds to 1e-8 (measured 7e-12).
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <string>

using namespace holdfast;

namespace {

const std::string kOut = "out/test_hold";

// The hold's mesh at cell size h, made by rank 0 (gmsh from cases/rolling-hold/hold.geo).
std::string HoldMesh(double h) {
  const std::string msh = kOut + "/hold-" + std::to_string((int)std::lround(32.26 / h)) + ".msh";
  int rank, status = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (!rank) {
    const std::string cmd = "mkdir -p " + kOut + " && gmsh -v 1 -2 -format msh41 -setnumber h " +
                            std::to_string(h) + " -o " + msh +
                            " " HOLDFAST_SOURCE_DIR "/cases/rolling-hold/hold.geo";
    status = std::system(cmd.c_str());
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  if (status) throw std::runtime_error("gmsh failed on hold.geo");
  return msh;
}

} // namespace

TEST(Hold, FlatCargoStaysAtRestWithItsWeightOnTheBottom) {
  const double rho = 2050, rhoAir = 1.2, g = 9.81, h = 4.977, H = 13.71;
  auto sim =
      test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/rolling-hold/scene.opts -dm_plex_filename " +
                  HoldMesh(32.26 / 68) +
                  " -frame_roll_amplitude 0 -holdfast_dt 0.05 -holdfast_time_end 2 -holdfast_output " + kOut +
                  " -holdfast_output_interval 0 -snes_atol 1e-11");
  Mesh &mesh = sim->mesh();
  Assembler &as = sim->assembler();
  const int iv = test::FieldOffset(*sim, "velocity"), ip = test::FieldOffset(*sim, "pressure"),
            is = test::FieldOffset(*sim, "soil");
  double local[3] = {0, 0, 0}, global[3]; // max cargo speed, max bottom pressure error, max rho g h
  const PetscScalar *u;
  VecGetArrayRead(sim->solution(), &u);
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    const PetscInt o = as.ownedIndex(c);
    if (o < 0) continue;
    const double *x = mesh.cells[c].x;
    if (u[o + is] > 0.5) local[0] = std::max(local[0], std::hypot(u[o + iv], u[o + iv + 1]));
    // the bottom row (0.43 m high at L/68), 2 m or more from the hoppers' feet at x = 6.35 and 25.91 m
    if (x[1] < 0.3 && x[0] > 8.35 && x[0] < 23.91) {
      const double exact = rho * g * (h - x[1]) + rhoAir * g * (H - h);
      local[1] = std::max(local[1], std::fabs(u[o + ip] - exact));
      local[2] = std::max(local[2], exact);
    }
  }
  VecRestoreArrayRead(sim->solution(), &u);
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  const test::Table series = test::LoadTable(kOut + "/series.csv");
  const double v0 = series.rows.front()[series.column("soil_volume_m3")],
               v1 = series.rows.back()[series.column("soil_volume_m3")];
  // the walls: the hoppers carry the same force, and the cargo no heeling moment (a symmetric mesh)
  const auto &last = series.rows.back();
  const double left = last[series.column("normal_force_hopper_left_N")],
               right = last[series.column("normal_force_hopper_right_N")],
               moment = last[series.column("heeling_moment_Nm")];
  PetscPrintf(PETSC_COMM_WORLD, "hoppers %.6e and %.6e N/m (asymmetry %.2e), heeling moment %.3e N m/m\n",
              left, right, std::fabs(left - right) / right, moment);
  EXPECT_GT(left, 4e5); // about the mean depth 3.5 m of cargo on the 7.04 m hopper, 7e4 Pa x 7.04 m
  EXPECT_LT(std::fabs(left - right) / right, 1e-8);   // measured 1e-9, the cargo's speed of round-off
  EXPECT_LT(std::fabs(moment), 1e-8 * right * 16.13); // measured 4e-9 of a hopper force's moment
  PetscPrintf(PETSC_COMM_WORLD,
              "hold at rest: max cargo speed %.3e m/s, bottom pressure error %.3e of rho g h, cargo volume "
              "%.6f m^2 changed by %.3e\n",
              global[0], global[1] / global[2], v0, std::fabs(v1 - v0) / v0);
  ASSERT_GT(global[2], 0) << "no bottom cells between the hoppers";
  EXPECT_LT(global[0], 1e-8);
  EXPECT_LT(global[1] / global[2], 1e-2);
  EXPECT_LT(std::fabs(v1 - v0) / v0, 1e-8);
  EXPECT_EQ(series.rows.back()[series.column("step")], 40);
}
