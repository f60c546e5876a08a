// Water/air tank at rest: the balanced force keeps it at rest to solver tolerance
// (max |v| < 1e-8 m/s after 100 steps of 1e-2 s), the pressure hydrostatic to 1e-6 relative and
// the water fraction unchanged to 1e-12.
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

using namespace holdfast;

TEST(Tank, StaysAtRestHydrostatically) {
  auto sim = test::Scene("-holdfast_physics free-surface -dm_plex_box_faces 20,20 -ic_water_box 0,1,0,0.5 "
                         "-holdfast_dt 1e-2 -holdfast_time_end 1 -holdfast_output out/test_tank "
                         "-ic_hydrostatic 0 -snes_atol 1e-11 -snes_rtol 1e-14 "
                         // a direct solve: the state at rest leaves a residual of round-off noise, which
                         // the iterative preconditioner needs not (and does not reliably) reduce further
                         "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps");
  Mesh &mesh = sim->mesh();
  Assembler &as = sim->assembler();
  const double g = 9.81, rw = 1000, ra = 1.2, h = 0.5, H = 1.0;
  auto exact = [&](double y) { return y < h ? rw * g * (h - y) + ra * g * (H - h) : ra * g * (H - y); };
  // gauge: the pinned cell (nearest the origin) holds p = 0
  double yPin = 1e300, pmax = 0, dev = 0, vmax = 0, dc = 0;
  const PetscScalar *u;
  VecGetArrayRead(sim->solution(), &u);
  double localMin[2] = {1e300, 0};
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    if (as.ownedIndex(c) < 0) continue;
    const double r2 = mesh.cells[c].x[0] * mesh.cells[c].x[0] + mesh.cells[c].x[1] * mesh.cells[c].x[1];
    if (r2 < localMin[0]) {
      localMin[0] = r2;
      localMin[1] = mesh.cells[c].x[1];
    }
  }
  struct {
    double d;
    int r;
  } in = {localMin[0], 0}, out;
  MPI_Comm_rank(PETSC_COMM_WORLD, &in.r);
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, PETSC_COMM_WORLD);
  yPin = localMin[1];
  MPI_Bcast(&yPin, 1, MPI_DOUBLE, out.r, PETSC_COMM_WORLD);
  const int iv = test::FieldOffset(*sim, "velocity"), ip = test::FieldOffset(*sim, "pressure"),
            iw = test::FieldOffset(*sim, "water");
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    const PetscInt o = as.ownedIndex(c);
    if (o < 0) continue;
    const double y = mesh.cells[c].x[1];
    const double pe = exact(y) - exact(yPin);
    pmax = std::max(pmax, std::fabs(pe));
    dev = std::max(dev, std::fabs(u[o + ip] - pe));
    vmax = std::max(vmax, std::hypot(u[o + iv], u[o + iv + 1]));
    dc = std::max(dc, std::fabs(u[o + iw] - (y < h ? 1.0 : 0.0)));
  }
  VecRestoreArrayRead(sim->solution(), &u);
  double loc[4] = {pmax, dev, vmax, dc}, glob[4];
  MPI_Allreduce(loc, glob, 4, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  PetscPrintf(PETSC_COMM_WORLD,
              "tank: max|v| %.3e m/s, pressure deviation %.3e relative, fraction change %.3e\n", glob[2],
              glob[1] / glob[0], glob[3]);
  EXPECT_LT(glob[2], 1e-8);
  EXPECT_LT(glob[1] / glob[0], 1e-6);
  EXPECT_LT(glob[3], 1e-12);
  EXPECT_EQ(test::SeriesValue("out/test_tank", "step"), 100);
}

// Air at rest beside an open side: an outlet holding the air column's hydrostatic pressure
// (-bc_right_pressure_density, _origin) keeps it at rest (max |v| < 1e-8 m/s after 1 s), whereas a
// uniform outlet pressure drives it through the side (here above 0.1 m/s; 2 m/s of air, carrying soil
// out, in the Bui collapse).
TEST(Tank, HydrostaticSideOutletKeepsAirAtRest) {
  auto maxSpeed = [](const std::string &extra) {
    const std::string out = "out/test_tank_outlet";
    auto sim = test::Scene(
        "-holdfast_physics free-surface -dm_plex_box_faces 10,10 -holdfast_dt 1e-2 "
        "-holdfast_time_end 1 -bc_top_type outlet -bc_right_type outlet -holdfast_output " +
        out +
        " -snes_atol 1e-11 -snes_rtol 1e-14 -ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps " +
        extra);
    EXPECT_EQ(sim->run(), 0);
    return test::LoadTable(out + "/series.csv").max("max_speed_m_s");
  };
  const double hydrostatic = maxSpeed("-bc_right_pressure_density 1.2 -bc_right_pressure_origin 1,1");
  const double uniform = maxSpeed("");
  PetscPrintf(PETSC_COMM_WORLD,
              "air beside an open side: max|v| %.3e m/s (hydrostatic outlet), %.3e m/s (uniform)\n",
              hydrostatic, uniform);
  EXPECT_LT(hydrostatic, 1e-8);
  EXPECT_GT(uniform, 0.1);
}

// Gravity in any direction (issue 12, item 5): the tank above with mesh and gravity both turned 10 degrees
// off the coordinate axes, the water given by its level against gravity. Nothing in the discretisation
// may prefer an axis, so it stays at rest as the upright tank does (max |v| < 1e-8 m/s over 1 s) and its
// water volume is the upright tank's, 0.5 m^2, to round-off.
TEST(Tank, RestsWithGravityOffTheCoordinateAxes) {
  const double a = 10 * M_PI / 180;
  char gravity[96];
  std::snprintf(gravity, sizeof gravity, "%.17g,%.17g", 9.81 * std::sin(a), -9.81 * std::cos(a));
  const std::string out = "out/test_tank_rotated";
  test::Scene("-holdfast_physics free-surface -dm_plex_box_faces 20,20 -holdfast_mesh_rotation 10 "
              "-flow_gravity " +
              std::string(gravity) +
              " -ic_water_level 0.5 -holdfast_dt 1e-2 -holdfast_time_end 1 -holdfast_output " + out +
              " -ic_hydrostatic 0 -snes_atol 1e-11 -snes_rtol 1e-14 -ksp_type preonly -pc_type lu "
              "-pc_factor_mat_solver_type mumps");
  const test::Table s = test::LoadTable(out + "/series.csv");
  const double vmax = s.max("max_speed_m_s"), water = s.rows.back().at(s.column("water_volume_m3"));
  PetscPrintf(PETSC_COMM_WORLD, "tank turned 10 degrees: max|v| %.3e m/s, water volume %.15g m^2\n", vmax,
              water);
  EXPECT_LT(vmax, 1e-8);
  EXPECT_NEAR(water, 0.5, 1e-12);
  EXPECT_EQ(test::SeriesValue(out, "step"), 100);
}

// One fluid under gravity 10 degrees off the mesh lines: the balanced face difference
// p_R - p_L + rho (Phi_R - Phi_L) of the discrete hydrostatic field is zero on every face, walls included,
// so the fluid stays at rest (max |v| < 1e-8 m/s over 1 s) from a zero pressure.
TEST(Tank, OneFluidRestsUnderObliqueGravity) {
  const double a = 10 * M_PI / 180;
  char gravity[96];
  std::snprintf(gravity, sizeof gravity, "%.17g,%.17g", 9.81 * std::sin(a), -9.81 * std::cos(a));
  const std::string out = "out/test_tank_oblique";
  test::Scene(
      "-holdfast_physics navier-stokes -flow_density 1000 -flow_viscosity 1e-3 -dm_plex_box_faces 16,16 "
      "-flow_gravity " +
      std::string(gravity) + " -holdfast_dt 1e-2 -holdfast_time_end 1 -holdfast_output " + out +
      " -snes_atol 1e-11 -snes_rtol 1e-14 -ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps");
  const double vmax = test::LoadTable(out + "/series.csv").max("max_speed_m_s");
  PetscPrintf(PETSC_COMM_WORLD, "one fluid, gravity 10 degrees off the mesh: max|v| %.3e m/s\n", vmax);
  EXPECT_LT(vmax, 1e-8);
}
