// The pressure level as a global unknown (issue 12, item 4): -flow_pressure_level mean fixes the level of
// a closed domain's pressure by sum_c w_c p_c = 0 with a Lagrange multiplier lambda instead of a pinned
// cell. The velocity is the pinned run's to solver tolerance, the pressure differs from it by a constant,
// the multiplier is zero at the solution and the mean pressure is zero; on 1 and 2 ranks. (The Jacobian's
// global row and column: test_jacobian; the refusal beside an outlet: test_cli.)
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <map>

using namespace holdfast;

namespace {

struct Comparison {
  double velocity = 0;     // max |v_mean - v_pin| / max |v_pin|
  double speed = 0;        // max |v_pin|
  double spread = 0;       // (max - min) of p_mean - p_pin over the cells, / (max - min) of p_pin
  double meanPressure = 0; // volume mean of p_mean / (max - min) of p_pin
  double multiplier = 0;   // largest |lambda| over the run
};

// Runs a scene with the pinned and with the mean pressure level; compares their last snapshots cell by cell.
Comparison Compare(const std::string &scene, const std::string &name) {
  const std::string pin = "out/test_level_" + name + "_pin", mean = "out/test_level_" + name + "_mean";
  test::Scene(scene + " -flow_pressure_level pin -holdfast_output " + pin);
  test::Scene(scene + " -flow_pressure_level mean -holdfast_output " + mean);
  const test::Table a = test::LoadTable(pin + "/cells.0001.csv", 1),
                    b = test::LoadTable(mean + "/cells.0001.csv", 1);
  const size_t x = a.column("x"), y = a.column("y"), vol = a.column("volume"), u = a.column("velocity_x"),
               v = a.column("velocity_y"), p = a.column("pressure");
  std::map<std::pair<long, long>, const std::vector<double> *> cells; // by centroid: partitions may differ
  auto key = [&](const std::vector<double> &r) {
    return std::make_pair(std::lround(r[x] * 1e9), std::lround(r[y] * 1e9));
  };
  for (const auto &r : b.rows) cells[key(r)] = &r;
  Comparison c;
  double dmin = 1e300, dmax = -1e300, pmin = 1e300, pmax = -1e300, dv = 0, pv = 0, volume = 0;
  EXPECT_EQ(a.rows.size(), b.rows.size());
  for (const auto &r : a.rows) {
    const std::vector<double> &s = *cells.at(key(r));
    c.speed = std::max(c.speed, std::hypot(r[u], r[v]));
    dv = std::max(dv, std::hypot(s[u] - r[u], s[v] - r[v]));
    dmin = std::min(dmin, s[p] - r[p]);
    dmax = std::max(dmax, s[p] - r[p]);
    pmin = std::min(pmin, r[p]);
    pmax = std::max(pmax, r[p]);
    pv += s[p] * s[vol];
    volume += s[vol];
  }
  c.velocity = dv / c.speed;
  c.spread = (dmax - dmin) / (pmax - pmin);
  c.meanPressure = pv / volume / (pmax - pmin);
  const test::Table series = test::LoadTable(mean + "/series.csv");
  for (const auto &r : series.rows)
    c.multiplier = std::max(c.multiplier, std::fabs(r.at(series.column("pressure_level"))));
  PetscPrintf(
      PETSC_COMM_WORLD,
      "%s: velocity difference %.2e of max |v| %.3g m/s, pressure difference spread %.2e, mean pressure "
      "%.2e of the range, max |lambda| %.2e\n",
      name.c_str(), c.velocity, c.speed, c.spread, c.meanPressure, c.multiplier);
  return c;
}

const std::string kDirect = " -ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps ";
const std::string kCavity =
    "-dm_plex_box_faces 16,16 -flow_density 1 -flow_viscosity 0.01 -bc_top_velocity 1,0 "
    "-holdfast_dt 0.5 -holdfast_time_end 2 ";

} // namespace

TEST(PressureLevel, CavityMeanAgreesWithPin) {
  const Comparison c = Compare(kCavity + "-snes_rtol 1e-12 -snes_atol 1e-13" + kDirect, "cavity");
  EXPECT_LT(c.velocity, 1e-9);
  EXPECT_LT(c.spread, 1e-9);
  EXPECT_LT(std::fabs(c.meanPressure), 1e-12);
  EXPECT_LT(c.multiplier, 1e-12);
}

TEST(PressureLevel, TankAtRestMeanAgreesWithPin) {
  const Comparison c =
      Compare("-holdfast_physics free-surface -dm_plex_box_faces 12,12 -ic_water_box 0,1,0,0.5 "
              "-holdfast_dt 1e-2 -holdfast_time_end 0.2 -ic_hydrostatic 0 -snes_atol 1e-11 "
              "-snes_rtol 1e-14" +
                  kDirect,
              "tank");
  EXPECT_LT(c.speed, 1e-8); // both at rest
  EXPECT_LT(c.spread, 1e-9);
  EXPECT_LT(std::fabs(c.meanPressure), 1e-12);
}

TEST(PressureLevel, DamBreakMeanAgreesWithPin) {
  const Comparison c =
      Compare("-holdfast_physics free-surface -dm_plex_box_faces 30,18 -dm_plex_box_upper 0.285,0.171 "
              "-ic_water_box 0,0.057,0,0.114 -holdfast_dt 5e-4 -holdfast_time_end 0.01 -snes_rtol "
              "1e-12 -snes_atol 1e-12" +
                  kDirect,
              "dambreak");
  EXPECT_LT(c.velocity, 1e-8);
  EXPECT_LT(c.spread, 1e-8);
  EXPECT_LT(std::fabs(c.meanPressure), 1e-12);
}

TEST(PressureLevel, DefaultFieldsplitSolvesTheMeanLevel) {
  // No -pc_type: the outer Schur split of the cell fields and the multiplier (SolverDefaults), the usual
  // velocity-pressure split nested in it. Same answer as the direct solve, to the Newton tolerance.
  const std::string scene = kCavity + "-snes_rtol 1e-10 -snes_atol 1e-12 -flow_pressure_level mean "
                                      "-holdfast_output ";
  test::Scene(scene + "out/test_level_fieldsplit");
  test::Scene(scene + "out/test_level_direct" + kDirect);
  const double a = test::SeriesValue("out/test_level_fieldsplit", "kinetic_energy_J"),
               b = test::SeriesValue("out/test_level_direct", "kinetic_energy_J");
  PetscPrintf(PETSC_COMM_WORLD, "mean level, fieldsplit against direct: kinetic energy %.12g, %.12g J\n", a,
              b);
  EXPECT_NEAR(a, b, 1e-8 * b);
}
