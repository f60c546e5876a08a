// Collapse of a water column (a = 0.057 m): water volume conserved to 1e-10 relative per step, the
// fraction within [0, 1], the surge front advancing; and on 2 ranks the same run as on 1 rank.
#include "../support/Scene.hpp"
#include <gtest/gtest.h>

using namespace holdfast;

namespace {

const std::string kColumn =
    "-holdfast_physics free-surface -dm_plex_box_faces 30,18 -dm_plex_box_upper 0.285,0.171 "
    "-ic_water_box 0,0.057,0,0.114 -snes_rtol 1e-10 -snes_atol 1e-10 ";

// A series.csv column over all rows.
std::vector<double> Column(const std::string &dir, const std::string &name) {
  const test::Table t = test::LoadTable(dir + "/series.csv");
  const size_t col = t.column(name);
  std::vector<double> v;
  for (const auto &r : t.rows) v.push_back(r.at(col));
  return v;
}

} // namespace

TEST(DamBreak, ConservesWaterKeepsBoundsAndAdvances) {
  auto sim = test::Scene(kColumn + "-holdfast_dt 1e-4 -holdfast_cfl_max 1 -holdfast_time_end 0.1 "
                                   "-holdfast_output out/test_dambreak");
  const std::string out = "out/test_dambreak";
  const std::vector<double> water = Column(out, "water_volume_m3"), minWater = Column(out, "min_water"),
                            maxWater = Column(out, "max_water"), fronts = Column(out, "front_m");
  ASSERT_GT(water.size(), 10u);
  const double v0 = water[0];
  double worstStep = 0, minc = 1, maxc = 0;
  for (size_t i = 1; i < water.size(); ++i) {
    worstStep = std::max(worstStep, std::fabs(water[i] - water[i - 1]) / v0);
    minc = std::min(minc, minWater[i]);
    maxc = std::max(maxc, maxWater[i]);
  }
  const double front = fronts.back();
  PetscPrintf(PETSC_COMM_WORLD,
              "dam break: %zu steps, worst water-volume change per step %.2e, c in [%.2e, %.6f], "
              "front at t = 0.1 s: %.4f m = %.2f a\n",
              water.size() - 1, worstStep, minc, maxc, front, front / 0.057);
  EXPECT_LT(worstStep, 1e-10);
  EXPECT_LT(std::fabs(water.back() - v0) / v0, 1e-10);
  EXPECT_GE(minc, -1e-15);
  EXPECT_LE(maxc, 1.0 + 1e-15);
  // The front has left the column (x = a) and not yet reached the far wall (5a).
  EXPECT_GT(front, 1.5 * 0.057);
  EXPECT_LT(front, 5 * 0.057);
  for (size_t i = 1; i < fronts.size(); ++i) EXPECT_GE(fronts[i], fronts[i - 1] - 1e-12) << "front receded";
}

TEST(DamBreak, TwoRanksAgreeWithOne) {
  PetscMPIInt size, rank;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (size < 2) GTEST_SKIP() << "run on 2 ranks (ctest dambreak_2ranks)";
  // Fixed step and a direct solver: the two runs then differ only by the Newton tolerance.
  const std::string opts = kColumn + "-holdfast_dt 5e-4 -holdfast_time_end 0.015 -pc_type lu "
                                     "-pc_factor_mat_solver_type mumps -snes_rtol 1e-10 -snes_atol 1e-10 ";
  auto par = test::Scene(opts + "-holdfast_output out/test_dambreak_np");
  std::vector<double> mpar;
  par->monitorValues(par->solution(), 0.015, &mpar);
  int ok = 1;
  if (!rank) {
    auto ser = test::Scene(opts + "-holdfast_output out/test_dambreak_np1", true, PETSC_COMM_SELF);
    std::vector<double> mser;
    ser->monitorValues(ser->solution(), 0.015, &mser);
    const char *names[] = {"kinetic energy", "max speed", "water", "air", "min c", "max c", "front"};
    for (size_t m = 0; m < mser.size(); ++m) {
      const double rel = std::fabs(mpar[m] - mser[m]) / std::max(1e-12, std::fabs(mser[m]));
      printf("1 vs %d ranks, %s: %.10g vs %.10g (rel %.1e)\n", size, names[m], mser[m], mpar[m], rel);
      if (m != 4 && rel > 1e-6) ok = 0;
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  EXPECT_TRUE(ok);
}
