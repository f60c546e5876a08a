// The error-controlled integrators (SUNDIALS IDA, and PETSc TS BDF with -ts_adapt_type basic) on the
// first 0.01 s of the column collapse (30x18): water volume conserved to 1e-10, and the kinetic
// energy close to implicit Euler at 2.5e-5 s (time-converged on this mesh: BE at 2.5e-5 and 5e-5 s
// differ by < 1e-5): BDF within 1e-3; IDA within 1e-2, because under IDA the Rhie-Chow coefficient
// uses the fixed time scale -holdfast_dt (1e-4 s) rather than the step, a slightly different operator.
// The step predictor (implicit Euler's first Newton iterate extrapolated from the last two states) changes
// where Newton starts, not where it ends: the same energy to Newton's tolerance, in fewer iterations.
#include "../support/Scene.hpp"
#include <cmath>
#include <gtest/gtest.h>

using namespace holdfast;

namespace {
const std::string kColumn =
    "-holdfast_physics free-surface -dm_plex_box_faces 30,18 -dm_plex_box_upper 0.285,0.171 "
    "-ic_water_box 0,0.057,0,0.114 -holdfast_time_end 0.01 -snes_rtol 1e-8 -snes_atol 1e-9 ";

double ReferenceEnergy() {
  static double ke = 0;
  if (ke == 0) {
    test::Scene(kColumn + "-holdfast_dt 2.5e-5 -holdfast_output out/test_integrators_be");
    ke = test::SeriesValue("out/test_integrators_be", "kinetic_energy_J");
  }
  return ke;
}

void ExpectCloseToReference(const std::string &opts, const std::string &out, double tolerance) {
  test::Scene(kColumn + opts + " -holdfast_output " + out);
  const double ke = test::SeriesValue(out, "kinetic_energy_J"), ref = ReferenceEnergy();
  const double v0 = test::SeriesValue(out, "water_volume_m3", 0),
               v = test::SeriesValue(out, "water_volume_m3");
  const double steps = test::SeriesValue(out, "step");
  PetscPrintf(PETSC_COMM_WORLD, "%s: %g steps, kinetic energy %.8g vs %.8g (rel %.1e), volume drift %.1e\n",
              opts.c_str(), steps, ke, ref, std::fabs(ke - ref) / ref, std::fabs(v - v0) / v0);
  EXPECT_LT(std::fabs(ke - ref) / ref, tolerance);
  EXPECT_LT(std::fabs(v - v0) / v0, 1e-10);
}
} // namespace

TEST(Integrators, IdaAgreesWithFineImplicitEuler) {
  ExpectCloseToReference("-holdfast_integrator ida -ida_rtol 1e-4 -ida_atol 1e-4 -holdfast_dt 1e-4",
                         "out/test_integrators_ida", 1e-2);
}

TEST(Integrators, ErrorControlledBdfAgreesWithFineImplicitEuler) {
  ExpectCloseToReference(
      "-ts_type bdf -ts_adapt_type basic -ts_rtol 1e-4 -ts_atol 1e-4 -holdfast_cfl_max 0 -holdfast_dt 1e-4",
      "out/test_integrators_bdf", 1e-3);
}

TEST(Integrators, StepPredictorChangesTheIterateNotTheSolution) {
  const std::string fixed = kColumn + "-holdfast_dt 1e-4 -holdfast_cfl_max 0 ";
  double ke[2], newton[2];
  for (int p = 0; p < 2; ++p) {
    const std::string out = p ? "out/test_integrators_predictor" : "out/test_integrators_last_state";
    test::Scene(fixed + "-holdfast_predictor " + (p ? "linear" : "none") + " -holdfast_output " + out);
    ke[p] = test::SeriesValue(out, "kinetic_energy_J");
    const test::Table t = test::LoadTable(out + "/series.csv");
    newton[p] = 0;
    for (const auto &row : t.rows) newton[p] += row[t.column("newton_its")];
  }
  PetscPrintf(PETSC_COMM_WORLD, "kinetic energy %.10g (last state) vs %.10g (predictor), Newton %g vs %g\n",
              ke[0], ke[1], newton[0], newton[1]);
  EXPECT_LT(std::fabs(ke[1] - ke[0]) / ke[0], 1e-6);
  EXPECT_LT(newton[1], 0.92 * newton[0]); // 213 against 242 at rtol 1e-8
}
