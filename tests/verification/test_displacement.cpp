// The displacement -> left Cauchy-Green chain alone (ch. 5 digest section 5.2, issue 5 criterion 5), under
// prescribed motions with exact solutions (-holdfast_physics kinematics):
//  (a) simple shear v = (gamma_dot (y - y0), 0): b = [[1 + g^2, g], [g, 1]] to 1e-6;
//  (b) a quarter rigid rotation: det F = 1 within 1e-2 at 64^2, the error falling under refinement (the
//      measure is over the material that stays at least 0.1 m from the boundary during the turn (radius
//      < 0.4 about the centre: a rotation keeps the radius), because the outflow boundary's donor values
//      are first order and their error travels inward along the characteristics);
//  (c) a uniform expansion, for which only the advective form of the transport is exact.
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <string>
#include <vector>

using namespace holdfast;

namespace {

test::Table Final(const std::string &out) {
  return test::LoadTable(out + "/cells.0001.csv", 1);
}

} // namespace

TEST(Displacement, SimpleShearGivesTheExactCauchyGreenTensor) {
  const std::string out = "out/test_displacement_shear";
  test::Scene(
      "-holdfast_physics kinematics -kinematics_motion shear -kinematics_rate 1 -dm_plex_box_faces 16,16 "
      "-holdfast_dt 0.05 -holdfast_time_end 0.5 -holdfast_output_interval 0.5 -pc_type lu -snes_rtol 1e-12 "
      "-holdfast_output " +
      out);
  const test::Table s = Final(out);
  const double g = 0.5; // gamma_dot t
  double err = 0;
  for (const auto &r : s.rows) {
    err = std::max(err, std::fabs(r[s.column("b_xx")] - (1 + g * g)));
    err = std::max(err, std::fabs(r[s.column("b_xy")] - g));
    err = std::max(err, std::fabs(r[s.column("b_yy")] - 1));
    err = std::max(err, std::fabs(r[s.column("det_F")] - 1));
  }
  PetscPrintf(PETSC_COMM_WORLD, "simple shear, gamma = 0.5: max |b - b_exact|, |det F - 1| = %.2e\n", err);
  EXPECT_LT(err, 1e-6);
}

TEST(Displacement, QuarterRotationKeepsDetF) {
  double previous = 1e300;
  for (int n : {16, 32, 64}) {
    const std::string out = "out/test_displacement_rotation";
    char opts[512];
    std::snprintf(
        opts, sizeof opts,
        "-holdfast_physics kinematics -kinematics_motion rotation -kinematics_rate 1.5707963267948966 "
        "-dm_plex_box_faces %d,%d -holdfast_dt %.17g -holdfast_time_end 1 -holdfast_output_interval 1 "
        "-ts_type bdf -ts_bdf_order 2 -pc_type lu -snes_rtol 1e-12 -snes_atol 1e-14 -holdfast_output %s",
        n, n, 0.25 / n, out.c_str());
    test::Scene(opts);
    const test::Table s = Final(out);
    double err = 0;
    for (const auto &r : s.rows)
      if (std::hypot(r[s.column("x")] - 0.5, r[s.column("y")] - 0.5) < 0.4)
        err = std::max(err, std::fabs(r[s.column("det_F")] - 1));
    PetscPrintf(PETSC_COMM_WORLD, "quarter rotation %d^2 (upwind, BDF2, dt = h/4): max |det F - 1| = %.3e\n",
                n, err);
    EXPECT_LT(err, previous) << n;
    previous = err;
  }
  EXPECT_LT(previous, 1e-2);
}

TEST(Displacement, OnlyTheAdvectiveFormIsExactForAnExpansion) {
  // v = e (x - x0, y - y0), div v = 2 e: u = (x - x0)(1 - exp(-e t)). The conservative form (3.33) adds
  // u div v; the advective one removes it (32^2, BDF2, to t = 0.5 s).
  double err[2];
  const char *forms[] = {"conservative", "advective"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = "out/test_displacement_expansion";
    test::Scene(
        std::string("-holdfast_physics kinematics -kinematics_motion expansion -kinematics_rate 1 "
                    "-dm_plex_box_faces 32,32 -holdfast_dt 0.0078125 -holdfast_time_end 0.5 "
                    "-holdfast_output_interval 0.5 -ts_type bdf -ts_bdf_order 2 -pc_type lu -snes_rtol "
                    "1e-12 -holdfast_output ") +
        out + " -granular_displacement_form " + forms[k]);
    const test::Table s = Final(out);
    const double f = 1 - std::exp(-0.5);
    err[k] = 0;
    for (const auto &r : s.rows) {
      const double dx = r[s.column("x")] - 0.5, dy = r[s.column("y")] - 0.5;
      err[k] = std::max(
          err[k], std::hypot(r[s.column("displacement_x")] - f * dx, r[s.column("displacement_y")] - f * dy));
    }
  }
  PetscPrintf(PETSC_COMM_WORLD, "expansion: max displacement error, conservative %.3e, advective %.3e\n",
              err[0], err[1]);
  EXPECT_LT(err[1], 5e-3);
  EXPECT_LT(err[1], 0.1 * err[0]);
}
