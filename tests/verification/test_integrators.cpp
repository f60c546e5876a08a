// The error-controlled integrators (SUNDIALS IDA, and PETSc TS BDF with -ts_adapt_type basic) on the
// first 0.01 s of the column collapse (30x18): water volume conserved to 1e-10, and the kinetic
// energy close to implicit Euler at 2.5e-5 s (time-converged on this mesh: BE at 2.5e-5 and 5e-5 s
// differ by < 1e-5): BDF within 1e-3; IDA within 1e-2, because under IDA the Rhie-Chow coefficient
// uses the fixed time scale -holdfast_dt (1e-4 s) rather than the step, a slightly different operator.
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
