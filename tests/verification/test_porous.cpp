// Rigid porous media (thesis ch. 2), criteria of the ch. 2 digest section 5 / issue 4:
//  1. a 1D Forchheimer channel: dp = rho g L (A* v + B* v^2) to 1e-6 relative for Q = 1...10 l/s of the
//     CEDEX permeameter, all three formulations, Newton in <= 5 iterations (thesis IC: inlet velocity);
//  3. a water/air tank at rest across a porous block (n: 1 -> 0.39): max |v| < 1e-8 m/s after 100
//     steps, pressure hydrostatic to 1e-6 relative;
//  4. zero resistance, uniform n = 0.39: F1 and F2 reproduce the clear-fluid column collapse (fraction
//     difference < 1e-6), F3 does not.
// and of the model: a zone given as a Gmsh volume region equals the same zone given as a box; the added
// mass C~ (2.17) enters the transient exactly; each water-fraction form conserves its own volume.
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

using namespace holdfast;

namespace {

const char *const kFormulations[] = {"f1", "f2", "f3"};

// Permeameter material (thesis 2.3.1): n = 0.4133, A* = 0.2729 s/m, B* = 29.766 s^2/m^2, L = 2 m,
// cross-section 0.118237 m^2; gravity off in the momentum equation, g = 9.81 only converts i.
const double kLength = 2.0, kArea = 0.118237;
double LawPressureDrop(double v) { // rho g L (A* v + B* v^2) [Pa]
  return 1000 * 9.81 * kLength * (0.2729 * v + 29.766 * v * v);
}
// 1D channel of that material between slip walls, one large implicit step; inlet velocity appended.
const std::string kChannelFlow =
    "-holdfast_physics navier-stokes -dm_plex_box_faces 40,2 -dm_plex_box_upper 2,0.1 -flow_density 1000 "
    "-flow_viscosity 1e-3 -bc_left_type inlet -bc_right_type outlet -bc_top_type slip -bc_bottom_type slip "
    "-porous_zone0_porosity 0.4133 -porous_zone0_law hydraulic-gradient -porous_zone0_hydraulic_a 0.2729 "
    "-porous_zone0_hydraulic_b 29.766 -holdfast_dt 1e4 -holdfast_time_end 1e4 -snes_rtol 1e-12 -snes_atol "
    "1e-10 ";
const std::string kChannel = kChannelFlow + "-porous_zone0_box 0,2,0,0.1 ";

std::string Velocity(double v) { // full precision: the criterion is 1e-6
  char s[64];
  std::snprintf(s, sizeof s, "%.17g,0", v);
  return s;
}

// Max (op MPI_MAX) or sum (MPI_SUM) over owned cells of f(cell, state), on every rank.
template <class F> double ReduceOverCells(Simulation &sim, F f, MPI_Op op) {
  Mesh &mesh = sim.mesh();
  Assembler &as = sim.assembler();
  const PetscScalar *u;
  VecGetArrayRead(sim.solution(), &u);
  double local = 0, global;
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    if (as.ownedIndex(c) < 0) continue;
    const double v = f(mesh.cells[c], &u[as.ownedIndex(c)]);
    local = op == MPI_MAX ? std::max(local, v) : local + v;
  }
  VecRestoreArrayRead(sim.solution(), &u);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, op, PETSC_COMM_WORLD);
  return global;
}
template <class F> double MaxOverCells(Simulation &sim, F f) {
  return ReduceOverCells(sim, f, MPI_MAX);
}
template <class F> double SumOverCells(Simulation &sim, F f) {
  return ReduceOverCells(sim, f, MPI_SUM);
}

// Least-squares slope of the pressure (component 2) along x over all owned cells.
double PressureSlope(Simulation &sim) {
  Mesh &mesh = sim.mesh();
  Assembler &as = sim.assembler();
  const PetscScalar *u;
  VecGetArrayRead(sim.solution(), &u);
  double s[5] = {0, 0, 0, 0, 0}, g[5]; // n, sum x, sum p, sum x^2, sum x p
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    if (as.ownedIndex(c) < 0) continue;
    const double x = mesh.cells[c].x[0], p = u[as.ownedIndex(c) + 2];
    s[0] += 1, s[1] += x, s[2] += p, s[3] += x * x, s[4] += x * p;
  }
  VecRestoreArrayRead(sim.solution(), &u);
  MPI_Allreduce(s, g, 5, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  return (g[0] * g[4] - g[1] * g[2]) / (g[0] * g[3] - g[1] * g[1]);
}

// Component k of the owned cells, by cell centre (so that ranks do not matter).
std::map<std::pair<long, long>, double> ComponentByCentre(Simulation &sim, int k) {
  std::map<std::pair<long, long>, double> v;
  Mesh &mesh = sim.mesh();
  const PetscScalar *u;
  VecGetArrayRead(sim.solution(), &u);
  for (PetscInt i = 0; i < mesh.numCells; ++i)
    if (sim.assembler().ownedIndex(i) >= 0)
      v[{std::lround(mesh.cells[i].x[0] * 1e6), std::lround(mesh.cells[i].x[1] * 1e6)}] =
          u[sim.assembler().ownedIndex(i) + k];
  VecRestoreArrayRead(sim.solution(), &u);
  return v;
}

} // namespace

TEST(Porous, ForchheimerChannelMatchesTheResistanceLaw) {
  for (const char *form : kFormulations)
    for (double Q : {1, 2, 4, 6, 8, 10}) {
      const double v = Q * 1e-3 / kArea, dpLaw = LawPressureDrop(v);
      const std::string vel = Velocity(v);
      auto sim = test::Scene(kChannel + "-holdfast_output out/test_porous_channel -porous_formulation " +
                             form + " -bc_left_velocity " + vel + " -ic_velocity " + vel);
      const double dp = -PressureSlope(*sim) * kLength;
      const int newton = (int)test::SeriesValue("out/test_porous_channel", "newton_its");
      PetscPrintf(PETSC_COMM_WORLD,
                  "channel %s Q = %4.1f l/s: dp %.6f Pa, law %.6f Pa, rel. error %.2e, %d Newton\n", form, Q,
                  dp, dpLaw, std::fabs(dp - dpLaw) / dpLaw, newton);
      EXPECT_LT(std::fabs(dp - dpLaw) / dpLaw, 1e-6) << form << " Q = " << Q;
      EXPECT_LE(newton, 5) << form << " Q = " << Q;
    }
}

TEST(Porous, SimpleDriverSolvesTheChannelToo) {
  const double v = 6e-3 / kArea, dpLaw = LawPressureDrop(v);
  const std::string vel = Velocity(v);
  auto sim = test::Scene(kChannel +
                         "-holdfast_output out/test_porous_simple -porous_formulation f1 "
                         "-holdfast_driver simple -bc_left_velocity " +
                         vel + " -ic_velocity " + vel);
  const double dp = -PressureSlope(*sim) * kLength;
  PetscPrintf(PETSC_COMM_WORLD, "channel SIMPLE f1 Q = 6 l/s: rel. error %.2e\n",
              std::fabs(dp - dpLaw) / dpLaw);
  EXPECT_LT(std::fabs(dp - dpLaw) / dpLaw, 1e-6);
}

TEST(Porous, TankAtRestAcrossAPorousBlock) {
  const double g = 9.81, rw = 1000, ra = 1.2, h = 0.5, H = 1.0;
  auto exact = [&](double y) { return y < h ? rw * g * (h - y) + ra * g * (H - h) : ra * g * (H - y); };
  for (const char *form : kFormulations) {
    auto sim =
        test::Scene(std::string("-holdfast_physics free-surface -dm_plex_box_faces 20,20 "
                                "-ic_water_box 0,1,0,0.5 -ic_hydrostatic 0 -holdfast_dt 1e-2 "
                                "-holdfast_time_end 1 -holdfast_output out/test_porous_tank "
                                "-porous_formulation ") +
                    form +
                    " -porous_zone0_box 0.4,0.6,0,1 -porous_zone0_porosity 0.39 -porous_zone0_law engelund "
                    "-porous_zone0_alpha 1000 -porous_zone0_beta 0.25 -porous_zone0_d50 3e-3 "
                    "-snes_atol 1e-11 -snes_rtol 1e-14 -ksp_type preonly -pc_type lu "
                    "-pc_factor_mat_solver_type mumps");
    // gauge: p = 0 in the pinned cell, the one nearest the origin (centre at h/2 above the floor)
    const double yPin = 0.025, pmax = rw * g * h;
    const double vmax =
        MaxOverCells(*sim, [](const CellGeom &, const double *u) { return std::hypot(u[0], u[1]); });
    const double dev = MaxOverCells(*sim, [&](const CellGeom &c, const double *u) {
      return std::fabs(u[2] - (exact(c.x[1]) - exact(yPin)));
    });
    PetscPrintf(PETSC_COMM_WORLD, "porous tank %s: max|v| %.3e m/s, pressure deviation %.3e relative\n", form,
                vmax, dev / pmax);
    EXPECT_LT(vmax, 1e-8) << form;
    EXPECT_LT(dev / pmax, 1e-6) << form;
    EXPECT_EQ(test::SeriesValue("out/test_porous_tank", "step"), 100) << form << ": rejected steps";
  }
}

TEST(Porous, ZeroResistanceEquivalence) {
  // Uniform n = 0.39 without resistance: F1 (v^ = n u) and F2 (v^F = u) are the clear-fluid equations
  // scaled; F3 advects the water with v^/n but solves Navier-Stokes for v^, so it must differ.
  const std::string column =
      "-holdfast_physics free-surface -dm_plex_box_faces 20,12 -dm_plex_box_upper 0.285,0.171 "
      "-ic_water_box 0,0.057,0,0.114 -holdfast_dt 1e-3 -holdfast_time_end 0.4 -snes_rtol 1e-10 -snes_atol "
      "1e-10 ";
  auto fraction = [](Simulation &sim) { return ComponentByCentre(sim, 3); };
  auto clear = test::Scene(column + "-holdfast_output out/test_porous_clear");
  const auto c0 = fraction(*clear);
  for (const char *form : kFormulations) {
    auto sim = test::Scene(column + "-holdfast_output out/test_porous_zero -porous_formulation " + form +
                           " -porous_zone0_box 0,0.285,0,0.171 -porous_zone0_porosity 0.39");
    const auto c = fraction(*sim);
    double local = 0, diff;
    for (const auto &[key, value] : c) local = std::max(local, std::fabs(value - c0.at(key)));
    MPI_Allreduce(&local, &diff, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    PetscPrintf(PETSC_COMM_WORLD,
                "zero resistance %s: max fraction difference to clear fluid at 0.4 s %.3e\n", form, diff);
    if (std::string(form) == "f3")
      EXPECT_GT(diff, 1e-2) << "F3 must not reproduce the clear-fluid collapse";
    else
      EXPECT_LT(diff, 1e-6) << form;
  }
}

TEST(Porous, RegionZoneEqualsBoxZone) {
  // The channel with porous material only in 0.6 < x < 1.4, once as a box and once as the Gmsh region
  // "rock" of the same cells (tests/data/labelled-channel.geo): the same solution to round-off.
  PetscMPIInt rank;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  const std::string msh = "out/labelled-channel.msh";
  if (!rank) {
    const std::string cmd = "gmsh -v 0 -2 " HOLDFAST_SOURCE_DIR "/tests/data/labelled-channel.geo -o " + msh;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  const std::string vel = Velocity(6e-3 / kArea);
  const std::string common = kChannelFlow + "-porous_formulation f1 -bc_left_velocity " + vel +
                             " -ic_velocity " + vel +
                             " -ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps ";
  auto box = test::Scene(common + "-holdfast_output out/test_porous_box -porous_zone0_box 0.6,1.4,0,0.1");
  auto region = test::Scene(common + "-holdfast_output out/test_porous_region -dm_plex_filename " + msh +
                            " -porous_zone0_region rock");
  const auto pb = ComponentByCentre(*box, 2), pr = ComponentByCentre(*region, 2);
  double local = 0, scale = 0, diff, pmax;
  for (const auto &[key, value] : pb) {
    local = std::max(local, std::fabs(value - pr.at(key)));
    scale = std::max(scale, std::fabs(value));
  }
  MPI_Allreduce(&local, &diff, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  MPI_Allreduce(&scale, &pmax, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  PetscPrintf(PETSC_COMM_WORLD, "region zone against box zone: max pressure difference %.3e of %.3f Pa\n",
              diff, pmax);
  EXPECT_GT(pmax, 100.0); // the zone resists
  EXPECT_LT(diff, 1e-9 * pmax);
}

TEST(Porous, AddedMassScalesTheTransient) {
  // One implicit Euler step of the uniform channel from u0 to the inlet's u1: the pressure gradient is
  // rho (1 + C~)/n (u1 - u0)/dt + rho g (A* u1 + B* u1^2) under F1 and F2 (the Darcy-velocity
  // transient), rho (1 + C~/n) (u1 - u0)/dt + the same resistance under F3 (transient in v^).
  const double n = 0.4133, C = 0.2074, u0 = 0.02, u1 = 0.05, dt = 0.5, rho = 1000;
  for (const char *form : kFormulations) {
    auto sim = test::Scene(kChannel + "-holdfast_output out/test_porous_added_mass -porous_formulation " +
                           form + " -porous_zone0_added_mass 0.2074 -bc_left_velocity " + Velocity(u1) +
                           " -ic_velocity " + Velocity(u0) + " -holdfast_dt 0.5 -holdfast_time_end 0.5");
    const double inertia = std::string(form) == "f3" ? 1 + C / n : (1 + C) / n;
    const double exact = rho * inertia * (u1 - u0) / dt + LawPressureDrop(u1) / kLength;
    const double slope = -PressureSlope(*sim);
    PetscPrintf(PETSC_COMM_WORLD, "added mass %s: dp/dx %.6f Pa/m, exact %.6f Pa/m, rel. error %.2e\n", form,
                slope, exact, std::fabs(slope - exact) / exact);
    EXPECT_LT(std::fabs(slope - exact) / exact, 1e-6) << form;
  }
}

TEST(Porous, EachFractionFormConservesItsVolume) {
  // A short dam break into a porous block with a sharp jump (n 1 -> 0.39): the conservative form keeps the
  // water volume int n c dV; the thesis' (2.46) keeps int c dV instead and so changes the water volume
  // once water enters the block.
  const std::string scene =
      "-holdfast_physics free-surface -dm_plex_box_faces 30,20 -dm_plex_box_upper 0.892,0.58 "
      "-bc_top_type outlet -bc_top_pressure 0 -bc_top_water 0 -ic_water_box 0,0.28,0,0.3 -ic_hydrostatic 0 "
      "-porous_formulation f1 -porous_zone0_box 0.30,0.59,0,0.58 -porous_zone0_porosity 0.39 "
      "-porous_zone0_law engelund -porous_zone0_alpha 1000 -porous_zone0_beta 0.25 -porous_zone0_d50 3e-3 "
      "-holdfast_dt 2e-3 -holdfast_time_end 0.3 -snes_rtol 1e-10 -snes_atol 1e-12 "
      "-holdfast_output out/test_porous_fraction_form -porous_fraction_form ";
  auto porosity = [](const CellGeom &c) { return c.x[0] > 0.30 && c.x[0] < 0.59 ? 0.39 : 1.0; };
  const int ic = 3;
  auto water = [&](Simulation &sim) {
    return SumOverCells(sim,
                        [&](const CellGeom &c, const double *u) { return porosity(c) * u[ic] * c.volume; });
  };
  auto fractions = [&](Simulation &sim) {
    return SumOverCells(sim, [&](const CellGeom &c, const double *u) { return u[ic] * c.volume; });
  };
  for (const char *form : {"conservative", "thesis"}) {
    auto sim = test::Scene(scene + form, false);
    const double water0 = water(*sim), fraction0 = fractions(*sim);
    ASSERT_EQ(sim->run(), 0);
    const double dWater = std::fabs(water(*sim) - water0) / water0;
    const double dFraction = std::fabs(fractions(*sim) - fraction0) / fraction0;
    PetscPrintf(PETSC_COMM_WORLD,
                "fraction form %s: int n c dV changed %.3e, int c dV changed %.3e (relative)\n", form, dWater,
                dFraction);
    if (std::string(form) == "conservative") {
      EXPECT_LT(dWater, 1e-8);
      EXPECT_GT(dFraction, 1e-2); // water has entered the block
    } else {
      EXPECT_LT(dFraction, 1e-8);
      EXPECT_GT(dWater, 1e-2);
    }
  }
}
