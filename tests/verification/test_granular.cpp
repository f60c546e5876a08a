// Rigid-perfectly-plastic soil in air (thesis ch. 3), criteria of the ch. 3 digest section 5 / issue 5:
//  3. the realistic-scale dam (4 x 2 m, rho = 1850 kg/m^3, phi = 25 degrees, m_c = 1e5 s) WITHOUT the
//     thesis' density ramp: every one of the first 100 steps of dt = 1e-4 s converges, the base gauge
//     pressure starts at rho g h = 36297 Pa, the soil area stays 8 m^2 (to round-off: nothing leaves);
//  2. (start of) the Bui et al. collapse at 10x the thesis' step: soil area conserved to round-off, the
//     soil fraction bounded in [0, 1] to 1e-6.
// Newton counts are printed, not asserted: they are performance figures (scripts/benchmark, the sweeps).
// On coarse meshes (the thesis' L/300 runs are benchmarks, not tests).
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using namespace holdfast;

TEST(Granular, RealisticScaleWithoutDensityRamp) {
  const std::string out = "out/test_granular_4m";
  auto sim = test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-dam-4m/scene.opts "
                         "-dm_plex_box_faces 60,20 -holdfast_time_end 0.01 -holdfast_output " +
                             out,
                         false);
  // Base gauge pressure at the left wall: the bottom cell's, extrapolated hydrostatically to the floor.
  const double rho = 1850, g = 9.81, dy = 0.2;
  auto basePressure = [&] {
    double local = 0, base;
    Mesh &mesh = sim->mesh();
    const PetscScalar *u;
    const int ip = test::FieldOffset(*sim, "pressure");
    VecGetArrayRead(sim->solution(), &u);
    for (PetscInt c = 0; c < mesh.numCells; ++c) {
      const PetscInt o = sim->assembler().ownedIndex(c);
      if (o >= 0 && mesh.cells[c].x[0] < 0.2 && mesh.cells[c].x[1] < dy) local = u[o + ip] + rho * g * dy / 2;
    }
    VecRestoreArrayRead(sim->solution(), &u);
    MPI_Allreduce(&local, &base, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    return base;
  };
  const double base0 = basePressure();
  ASSERT_EQ(sim->run(), 0);
  const double base = basePressure();
  const double steps = test::SeriesValue(out, "step"), rejected = test::SeriesValue(out, "rejected_steps");
  const double newtonMax = test::LoadTable(out + "/series.csv").max("newton_its");
  const double area = test::SeriesValue(out, "soil_volume_m3");
  PetscPrintf(
      PETSC_COMM_WORLD,
      "4 x 2 m dam, no density ramp: %g steps, %g rejected, at most %g Newton iterations per step; base "
      "gauge pressure at the wall %.1f Pa initially (rho g h = 36297 Pa), %.1f Pa at 0.01 s; soil area "
      "%.12g m^2\n",
      steps, rejected, newtonMax, base0, base, area);
  EXPECT_EQ(steps, 100);
  EXPECT_EQ(rejected, 0);
  // The hydrostatic start from the soil box (a check of the initial state, rho g h exactly).
  EXPECT_LT(std::fabs(base0 - 36297) / 36297, 1e-12);
  // Once solved, part of the weight hangs on the no-slip wall (a stiff regularised soil carries shear),
  // which can only unload the base: below rho g h. (No reference fixes how much: 0.83 rho g h measured.)
  EXPECT_LT(base, 36297);
  // Nothing leaves in 0.01 s: the soil area is conserved to round-off (0 change to 12 digits measured).
  EXPECT_LT(std::fabs(area - 8) / 8, 1e-10);
}

TEST(Granular, BuiCollapseAtTenTimesTheThesisStep) {
  const std::string out = "out/test_granular_bui";
  test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-collapse/scene.opts "
              "-dm_plex_box_faces 30,10 -holdfast_dt 1e-3 -holdfast_time_end 0.1 -holdfast_output " +
              out);
  const double area0 = test::SeriesValue(out, "soil_volume_m3", 0),
               area = test::SeriesValue(out, "soil_volume_m3");
  const test::Table series = test::LoadTable(out + "/series.csv");
  const double lo = series.min("min_soil"), hi = series.max("max_soil");
  const double front = test::SeriesValue(out, "front_m");
  PetscPrintf(
      PETSC_COMM_WORLD,
      "Bui collapse to 0.1 s at dt 1e-3 s: soil area %.12g -> %.12g m^2, soil fraction in [%.2e, 1 + %.2e], "
      "front at %.3f m\n",
      area0, area, lo, hi - 1, front);
  EXPECT_LT(std::fabs(area - area0) / area0, 1e-10); // 0 change to 12 digits measured
  EXPECT_GT(lo, -1e-6);
  EXPECT_LT(hi, 1 + 1e-6);
  EXPECT_GT(front, 0.2); // the column has started to spread
  // and no faster than an ideal fluid would: Ritter's frictionless dam-break front x0 + 2 sqrt(g h0) t
  // (Ritter 1892; column 0.2 x 0.1 m), which any friction or cohesion only slows (0.230 m measured).
  EXPECT_LT(front, 0.2 + 2 * std::sqrt(9.81 * 0.1) * 0.1);
}

TEST(Granular, CourantStepLeavesOutTheDiluteFilm) {
  // The Bui collapse at Courant 1 with -vof_courant_fraction_min 0.05: the step planned after step 60 is the
  // one at which the fastest cell holding 5 % soil or more has Courant number 1, while the film of less
  // soil running ahead of the toe (and the air) would have held it back.
  const std::string out = "out/test_granular_courant_film";
  auto sim = test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-collapse/scene.opts "
                         "-dm_plex_box_faces 30,10 -holdfast_dt 1e-3 -holdfast_cfl_max 1 "
                         "-vof_courant_fraction_min 0.05 -holdfast_steps_max 60 -holdfast_output " +
                         out);
  PetscReal next;
  ASSERT_EQ(TSGetTimeStep(sim->ts(), &next), 0);
  const Mesh &mesh = sim->mesh();
  const int ic = test::FieldOffset(*sim, "soil"), iv = test::FieldOffset(*sim, "velocity");
  double local[2] = {0, 0}, courant[2]; // the largest Courant number of the soil's cells, and of all cells
  const PetscScalar *u;
  VecGetArrayRead(sim->solution(), &u);
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    const PetscInt o = sim->assembler().ownedIndex(c);
    if (o < 0) continue;
    const double co = CellCourant(CourantMeasure::Speed, mesh, c, &u[o + iv], next);
    if (u[o + ic] >= 0.05) local[0] = std::max(local[0], co);
    local[1] = std::max(local[1], co);
  }
  VecRestoreArrayRead(sim->solution(), &u);
  MPI_Allreduce(local, courant, 2, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  PetscPrintf(PETSC_COMM_WORLD,
              "Bui collapse on 30x10, step 61 planned at %.3e s: Courant number %.12g in the soil, %.4g in "
              "the film and the air\n",
              next, courant[0], courant[1]);
  EXPECT_NEAR(courant[0], 1, 1e-12);
  EXPECT_GT(courant[1], 2); // 2.66 measured
}

TEST(Granular, ContinuationInMcRunsTenTimesTheThesisStep) {
  // The same dam at dt = 1e-3 s from rest: m_c grows from 1e2 s to 1e5 s over the first 20 ms (20 steps of
  // a 2.5 s run). Without it the first step is retried down to 7.5e-5 s.
  const std::string out = "out/test_granular_4m_ramp";
  test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-dam-4m/scene.opts "
              "-dm_plex_box_faces 60,20 -holdfast_dt 1e-3 -holdfast_time_end 0.05 -granular_mc_initial 1e2 "
              "-granular_mc_ramp_time 0.02 -holdfast_output " +
              out);
  const double steps = test::SeriesValue(out, "step"), rejected = test::SeriesValue(out, "rejected_steps");
  const double newtonMax = test::LoadTable(out + "/series.csv").max("newton_its");
  PetscPrintf(PETSC_COMM_WORLD,
              "4 x 2 m dam at dt = 1e-3 s with m_c continuation: %g steps, %g rejected, at most %g Newton "
              "iterations per step\n",
              steps, rejected, newtonMax);
  EXPECT_EQ(steps, 50);
  EXPECT_EQ(rejected, 0);
}

TEST(Granular, EllipticSolidVelocityRemovesTheSurfaceStrain) {
  // Displacement carried by c_S v (3.34) against the elliptic solid velocity (5.3, a_w = (2 dx)^2): the
  // largest strain norm in surface cells (0.1 < c < 0.9) of the Bui collapse at 0.1 s.
  double surface[2];
  const char *carriers[] = {"soil", "elliptic"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = std::string("out/test_granular_strain_") + carriers[k];
    test::Scene(
        "-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-collapse/scene.opts "
        "-dm_plex_box_faces 30,10 -holdfast_dt 1e-3 -holdfast_time_end 0.1 -holdfast_output_interval 0.1 "
        "-granular_mc_initial 1e2 -granular_mc_ramp_time 0.02 -granular_elliptic_aw 1.6e-3 "
        "-granular_displacement_velocity " +
        std::string(carriers[k]) + " -holdfast_output " + out);
    const test::Table cells = test::LoadTable(out + "/cells.0001.csv", 1);
    const size_t ic = cells.column("soil"), ie = cells.column("strain_norm");
    surface[k] = 0;
    for (const auto &r : cells.rows)
      if (r.at(ic) > 0.1 && r.at(ic) < 0.9) surface[k] = std::max(surface[k], r.at(ie));
  }
  PetscPrintf(PETSC_COMM_WORLD,
              "largest surface strain norm: carried by c_S v %.3f, by the elliptic v^S %.3f\n", surface[0],
              surface[1]);
  EXPECT_LT(surface[1], 0.5 * surface[0]);
}

TEST(Granular, DisplacementSolvedAfterEachStepIsTheCoupledSolution) {
  // The displacement is read by no other equation (a follower): by default each step solves Newton's
  // system without it, then it alone, in one linear solve with the new velocity (-holdfast_followers
  // after). That is the same discrete solution as the coupled solve: the Bui collapse on 30 x 10 cells for
  // 20 steps of 1e-3 s, both to Newton's 1e-10 and the followers' 1e-12, every field of every cell.
  const char *modes[] = {"after", "coupled"};
  std::vector<double> state[2];
  std::unique_ptr<Simulation> sims[2];
  for (int k = 0; k < 2; ++k) {
    sims[k] = test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-collapse/scene.opts "
                          "-dm_plex_box_faces 30,10 -holdfast_dt 1e-3 -holdfast_time_end 0.02 "
                          "-holdfast_output_interval 0 -granular_mc_initial 1e2 -granular_mc_ramp_time 0.02 "
                          "-snes_rtol 1e-10 -holdfast_output out/test_granular_followers "
                          "-holdfast_followers " +
                          std::string(modes[k]) + (k == 0 ? " -followers_ksp_rtol 1e-12" : ""));
    const PetscScalar *u;
    PetscInt n;
    VecGetLocalSize(sims[k]->solution(), &n);
    VecGetArrayRead(sims[k]->solution(), &u);
    state[k].assign(u, u + n);
    VecRestoreArrayRead(sims[k]->solution(), &u);
  }
  EXPECT_TRUE(sims[0]->followersAfter());
  EXPECT_FALSE(sims[1]->followersAfter());
  ASSERT_EQ(state[0].size(), state[1].size());
  const Simulation &sim = *sims[0];
  const Assembler &as = sims[0]->assembler();
  for (const char *field : {"velocity", "pressure", "soil", "displacement"}) {
    const int off = test::FieldOffset(sim, field),
              nk = std::string(field) == "velocity" || std::string(field) == "displacement" ? 2 : 1;
    double diff = 0, size = 0;
    for (PetscInt c = 0; c < sims[0]->mesh().numCells; ++c) {
      if (as.ownedIndex(c) < 0) continue;
      for (int k = 0; k < nk; ++k) {
        const size_t i = as.ownedIndex(c) + off + k;
        diff = std::max(diff, std::fabs(state[0][i] - state[1][i]));
        size = std::max(size, std::fabs(state[1][i]));
      }
    }
    MPI_Allreduce(MPI_IN_PLACE, &diff, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, &size, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    PetscPrintf(PETSC_COMM_WORLD, "followers after against coupled: %s differs by %.2e of its largest %.3e\n",
                field, diff / size, size);
    EXPECT_GT(size, 0.0) << field;
    EXPECT_LT(diff, 1e-12 * size) << field; // measured 4e-16-6e-16: the same Newton iterates
  }
}

TEST(Granular, PicardWarmUpAppliesUnderIda) {
  // -granular_picard_iterations K holds the viscosity fixed in the Jacobian of the first K iterations of
  // every nonlinear solve, under IDA too (it needs the SNES iteration number in IDA's Jacobian callback).
  // It changes the path of each solve, not its answer.
  double newtonMean[2], energy[2], steps[2];
  const char *picard[] = {"0", "3"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = std::string("out/test_granular_ida_picard") + picard[k];
    test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/granular-dam-4m/scene.opts "
                "-dm_plex_box_faces 30,10 -holdfast_time_end 5e-3 -holdfast_output_interval 0 "
                "-holdfast_integrator ida -granular_mc_initial 1e2 -granular_mc_ramp_time 0.02 "
                "-granular_picard_iterations " +
                std::string(picard[k]) + " -holdfast_output " + out);
    const test::Table series = test::LoadTable(out + "/series.csv");
    steps[k] = test::SeriesValue(out, "step");
    double sum = 0;
    for (size_t r = 1; r < series.rows.size(); ++r) sum += series.rows[r].at(series.column("newton_its"));
    newtonMean[k] = sum / steps[k];
    energy[k] = test::SeriesValue(out, "kinetic_energy_J");
  }
  PetscPrintf(
      PETSC_COMM_WORLD,
      "IDA on the dam to 5 ms: %g / %g steps, %.2f / %.2f nonlinear iterations a step, kinetic energy "
      "%.6g / %.6g J (Picard 0 / 3)\n",
      steps[0], steps[1], newtonMean[0], newtonMean[1], energy[0], energy[1]);
  EXPECT_GT(newtonMean[1], newtonMean[0] + 0.5); // measured 3.82 -> 5.07; equal if IDA ignored Picard
  EXPECT_LT(std::fabs(energy[1] - energy[0]) / energy[0], 1e-3); // IDA rtol 1e-4; measured: equal to 6 digits
}
