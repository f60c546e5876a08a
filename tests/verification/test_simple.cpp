// The SIMPLE driver solves the same discrete system as the monolithic Newton solver: from the same
// state with the same steps, the two agree to the nonlinear tolerance (relative field difference
// <= 1e-6, issue 3), on the steady cavity and on the column collapse, on 1 and 2 ranks.
#include "../support/Scene.hpp"
#include <algorithm>
#include <cmath>
#include <map>
#include <gtest/gtest.h>

using namespace holdfast;

namespace {

// Per field: |a_f - b_f|_2 / |b_f|_2, from the last cell snapshots of two runs. The snapshots are in
// cell-centre order, so the comparison does not depend on how each run was partitioned.
std::vector<double> FieldDifference(const std::string &a, const std::string &b) {
  auto read = [](const std::string &path, std::vector<std::string> *names) {
    auto rows = test::ReadTable(path, names, 1); // after the "# time" line
    std::sort(rows.begin(), rows.end());         // by the cell centre
    return rows;
  };
  std::vector<std::string> names, namesB;
  const auto A = read(a, &names), B = read(b, &namesB);
  EXPECT_EQ(A.size(), B.size());
  EXPECT_GT(A.size(), 0u);
  std::map<std::string, std::pair<double, double>> sums; // field: (|a-b|^2, |b|^2)
  const size_t first = std::find(names.begin(), names.end(), "volume") - names.begin() + 1;
  for (size_t i = 0; i < std::min(A.size(), B.size()); ++i)
    for (size_t k = first; k < names.size(); ++k) {
      const std::string field = names[k].substr(0, names[k].find("velocity_") == 0 ? 8 : std::string::npos);
      sums[field].first += std::pow(A[i][k] - B[i][k], 2);
      sums[field].second += std::pow(B[i][k], 2);
    }
  std::vector<double> rel;
  for (const auto &[field, s] : sums) {
    rel.push_back(std::sqrt(s.first / std::max(s.second, 1e-300)));
    PetscPrintf(PETSC_COMM_WORLD, "  %-9s relative difference SIMPLE vs Newton: %.2e\n", field.c_str(),
                rel.back());
  }
  return rel;
}

void ExpectSameSolution(const std::string &scene, const std::string &out) {
  const std::string tight = "-snes_rtol 1e-11 -snes_atol 1e-12 -ksp_rtol 1e-10 ";
  auto newton = test::Scene(scene + tight + "-holdfast_output " + out + "_newton");
  auto simple = test::Scene(scene + tight + "-holdfast_driver simple -holdfast_output " + out + "_simple");
  EXPECT_EQ(test::SeriesValue(out + "_newton", "time_s"), test::SeriesValue(out + "_simple", "time_s"));
  // No step rejected: both took exactly the same steps.
  for (const std::string &run : {out + "_newton", out + "_simple"}) {
    double rejected = 0;
    for (int row = 1; row <= (int)test::SeriesValue(run, "step"); ++row)
      rejected += test::SeriesValue(run, "rejected_steps", row);
    EXPECT_EQ(rejected, 0) << run;
  }
  for (double r : FieldDifference(out + "_simple/cells.0001.csv", out + "_newton/cells.0001.csv"))
    EXPECT_LT(r, 1e-6);
}

} // namespace

TEST(Simple, AgreesWithNewtonOnTheSteadyCavity) {
  // Re = 100 on 16^2, marched to steady state with steps of 2 s (about 50 lid-transit Courant).
  ExpectSameSolution("-holdfast_physics navier-stokes -dm_plex_box_faces 16,16 -flow_density 1 "
                     "-flow_viscosity 0.01 -flow_convection quick -bc_top_velocity 1,0 -holdfast_dt 2 "
                     "-holdfast_time_end 20 ",
                     "out/test_simple_cavity");
}

TEST(Simple, AgreesWithNewtonOnTheColumnCollapse) {
  // Fixed steps small enough for SIMPLE (see scripts/sweep for its stability limit).
  ExpectSameSolution("-holdfast_physics free-surface -dm_plex_box_faces 30,18 -dm_plex_box_upper 0.285,0.171 "
                     "-ic_water_box 0,0.057,0,0.114 -holdfast_dt 2.5e-5 -holdfast_time_end 1e-3 ",
                     "out/test_simple_collapse");
}
