// The cargo hold of thesis ch. 6 at rest (ch. 6 digest scene S1): wet nickel ore (phi = 0, C = 2.7 kPa,
// rho = 2050 kg/m^3) loaded flat to h = 4.977 m in cases/rolling-hold's hold, meshed at L/68, with the
// rolling frame at zero amplitude, for 2 s. On the hold's layered mesh the state at rest is a discrete
// equilibrium: the cargo stays at rest to round-off (measured 1e-9 m/s; asserted 1e-8, where S1 proposes
// 1e-4); the pressure on the bottom away from the hoppers is the cargo's and the air column's weight,
// rho g (h - y) + rho_air g (H - h), within S1's 1 % (measured 0.86 %: the arctan rule weighs the
// interface row's c = 0.35 as 0.26 of the cargo's density, a row's deficit that shrinks with the mesh); and
// the cargo's volume holds to 1e-8 (measured 7e-12).
//
// The hull whose roll is an unknown (ch. 6 digest scene S9, issue 14 scene 5a): a cargo made rigid (C =
// 1 MPa) in the hull of the loaded Jian Fu Star rolls freely with the period 2 pi k / sqrt(g GM) of the
// ship's own radius of gyration and GM, whatever the hold carries; and the hull's rows have the
// residual's derivative in the AD Jacobian, in both forms of the hold's moment (with water in the hold: a
// difference quotient's step takes the air's c = 0 below zero, where the ore's viscosity of 1e6 Pa s makes
// the mixture's negative and the face's harmonic mean turns arithmetic, a jump no Newton iterate sees). A
// slack water tank under a steady heeling moment heels by the angle of the ship's GM less the free
// surface's correction (issue 14 scene 5b); the partitioned coupling converges to the monolithic solution
// (5c).
#include "../support/Scene.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <string>

using namespace holdfast;

namespace {

const std::string kOut = "out/test_hold";

// The hold's mesh at cell size h, made by rank 0 (gmsh from cases/rolling-hold/hold.geo); with fine > 0,
// graded above that height [m].
std::string HoldMesh(double h, double fine = 0) {
  const std::string graded = fine > 0 ? "-fine" + std::to_string(fine) : "",
                    msh = kOut + "/hold-" + std::to_string((int)std::lround(32.26 / h)) + graded + ".msh";
  int rank, status = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (!rank) {
    const std::string cmd = "mkdir -p " + kOut + " && gmsh -v 1 -2 -format msh41 -setnumber h " +
                            std::to_string(h) + (fine > 0 ? " -setnumber fine " + std::to_string(fine) : "") +
                            " -o " + msh + " " HOLDFAST_SOURCE_DIR "/cases/rolling-hold/hold.geo";
    status = std::system(cmd.c_str());
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  if (status) throw std::runtime_error("gmsh failed on hold.geo");
  return msh;
}

// The flat cargo at rest on the mesh msh for 2 s: its speed, the bottom pressure, the hoppers' forces and
// the heeling moment, its volume.
void ExpectFlatCargoAtRest(const std::string &msh) {
  const double rho = 2050, rhoAir = 1.2, g = 9.81, h = 4.977, H = 13.71;
  auto sim =
      test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/rolling-hold/hold.opts -dm_plex_filename " +
                  msh + " -frame_roll_amplitude 0 -holdfast_dt 0.05 -holdfast_time_end 2 -holdfast_output " +
                  kOut + " -holdfast_output_interval 0");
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

} // namespace

TEST(Hold, FlatCargoStaysAtRestWithItsWeightOnTheBottom) {
  ExpectFlatCargoAtRest(HoldMesh(32.26 / 68));
}

// The same on a mesh graded above 6 m, as the thesis' coarsens above the cargo: its rows stay horizontal,
// so the state at rest stays a discrete equilibrium.
TEST(Hold, FlatCargoStaysAtRestOnTheGradedMesh) {
  ExpectFlatCargoAtRest(HoldMesh(32.26 / 68, 6));
}

TEST(Hold, SlidingCargoConvergesAtTheFullStep) {
  // Case C3 (10 degrees over 15 s) on L/34 at dt = 0.1 s: the wet ore yields from 5.5 s on and slides
  // towards the low side. The fractions' bounds are a variational inequality (hold.opts): where Newton's
  // step was clipped at c = 0 instead, the air cells above the sliding ore kept a momentum residual no
  // iterate removed: between 5.5 and 6.5 s five steps failed at 50 iterations and were retried smaller, and
  // the 33 steps took 21.5 iterations each.
  auto sim =
      test::Scene("-options_file " HOLDFAST_SOURCE_DIR "/cases/rolling-hold/hold.opts -dm_plex_filename " +
                  HoldMesh(32.26 / 34) +
                  " -frame_roll_amplitude 10 -frame_roll_period 15 -holdfast_dt 0.1 -holdfast_time_end 6.5 "
                  "-holdfast_output " +
                  kOut + " -holdfast_output_interval 0");
  const test::Table series = test::LoadTable(kOut + "/series.csv");
  int rejected = 0, newton = 0;
  for (const auto &row : series.rows) {
    rejected += (int)row[series.column("rejected_steps")];
    newton += (int)row[series.column("newton_its")];
  }
  const auto &first = series.rows.front(), &last = series.rows.back();
  const double shift = last[series.column("soil_cog_x_m")] - first[series.column("soil_cog_x_m")];
  const double volume = last[series.column("soil_volume_m3")] / first[series.column("soil_volume_m3")] - 1;
  PetscPrintf(PETSC_COMM_WORLD,
              "C3 on L/34 to 6.5 s: %d steps, %d rejected, %.2f Newton iterations a step, the cargo's centre "
              "moved %.3f m, its volume by %.2e\n",
              (int)series.rows.size() - 1, rejected, newton / (series.rows.size() - 1.0), shift, volume);
  EXPECT_EQ(rejected, 0);
  // measured 3.48 a step (hold.opts), 3.57 before l2refine went on where its step lands above the bracket's
  // middle, 4.06 with HRIC's sharp corners, 5.11 from the extrapolated start
  EXPECT_LT(newton, 4.0 * (series.rows.size() - 1));
  EXPECT_GT(std::fabs(shift), 2.0); // measured 3.04 m: the cargo slides
  // soil mist through the open top: measured 3.4e-7 with either line search (7e-5 in earlier sessions'
  // builds)
  EXPECT_LT(std::fabs(volume), 1e-5);
}

namespace {
// The hold at L/34 with the hull: the flat ore (or a rigid one), heeled by theta0 at the start.
std::string HullScene(const std::string &extra) {
  return "-options_file " HOLDFAST_SOURCE_DIR "/cases/rolling-hold/hold.opts -dm_plex_filename " +
         HoldMesh(32.26 / 34) + " -hull_roll -holdfast_output " + kOut + " -holdfast_output_interval 0 " +
         extra;
}
} // namespace

TEST(Hull, RigidCargoRollsWithTheLoadedShipsPeriod) {
  // k = 0.317 B (B = 31.2 m), GM = 5 m, the -hull_* defaults: T = 8.8731 s, the digest's 8.87 s.
  const double k = 0.317 * 31.2, gm = 5.0, g = 9.81, exact = 2 * M_PI * k / std::sqrt(g * gm);
  auto sim =
      test::Scene(HullScene("-granular_cohesion 1e6 -hull_roll_initial 2 -ts_type bdf -holdfast_dt 0.1 "
                            "-holdfast_time_end 9.5"));
  const test::Table series = test::LoadTable(kOut + "/series.csv");
  const size_t it = series.column("time_s"), ia = series.column("roll_angle_deg");
  std::vector<double> crossings, peaks;
  for (size_t r = 1; r < series.rows.size(); ++r) {
    const double a0 = series.rows[r - 1][ia], a1 = series.rows[r][ia], t0 = series.rows[r - 1][it],
                 t1 = series.rows[r][it];
    if ((a0 > 0) != (a1 > 0)) crossings.push_back(t0 + (t1 - t0) * a0 / (a0 - a1));
    if (r + 1 < series.rows.size() && std::fabs(a1) >= std::fabs(a0) &&
        std::fabs(a1) >= std::fabs(series.rows[r + 1][ia]))
      peaks.push_back(std::fabs(a1));
  }
  ASSERT_EQ(crossings.size(), 2u);
  ASSERT_EQ(peaks.size(), 2u);
  const double period = 2 * (crossings[1] - crossings[0]);
  PetscPrintf(PETSC_COMM_WORLD,
              "rigid cargo: free roll period %.5f s against %.5f s (%.3e), peaks %.5f, %.5f deg\n", period,
              exact, period / exact - 1, peaks[0], peaks[1]);
  // BDF2's phase error at omega dt = 0.07 is most of the measured 0.16 %
  EXPECT_LT(std::fabs(period / exact - 1), 3e-3);
  EXPECT_GT(peaks[1], 0.995 * 2); // measured 1.9963 deg after one period: BDF2's damping, the cargo's creep
}

TEST(Hull, JacobianOfTheHullRows) {
  // Water to 4.977 m, two steps after a heel of 5 degrees: it sloshes, the hull accelerates. Upwind
  // fractions, as HRIC's switches are not differentiable; the Coriolis force on, so the contents' moment
  // reads the velocity.
  for (const char *moment : {"contents", "walls"}) {
    auto sim = test::Scene(
        HullScene("-holdfast_physics free-surface -ic_water_level 4.977 -granular_displacement 0 "
                  "-vof_scheme upwind -hull_roll_initial 5 -holdfast_dt 0.1 -holdfast_time_end 0.2 "
                  "-hull_moment " +
                  std::string(moment)));
    const double e = test::JacobianError(*sim);
    PetscPrintf(PETSC_COMM_WORLD, "hull, %s moment: Jacobian error %g\n", moment, e);
    EXPECT_LT(e, 1e-8) << moment; // measured 1e-9: round-off of the difference quotient
  }
}

TEST(Hull, PartitionedCouplingConvergesToTheMonolithicSolution) {
  // The rigid cargo's free roll, three steps: the hull's angle after each coupling, monolithic and
  // partitioned (the globals under-relaxed by 0.4; each Newton iterate moves the cargo with the hull frozen
  // and the hull with the cargo frozen), to the same SNES tolerance. Near that tolerance, 1e-10, round-off
  // keeps the residual from halving every 10 iterations, so hold.opts' stall test is off. HRIC's corners are
  // sharp here: rounded (hold.opts), the monolithic solve creeps near 1e-10 (51 iterations on 1 rank, 91 on
  // 2) and the comparison would measure round-off, not the coupling.
  double angle[2];
  int iterations[2];
  for (int p = 0; p < 2; ++p) {
    auto sim = test::Scene(HullScene("-granular_cohesion 1e6 -hull_roll_initial 2 -holdfast_dt 0.1 "
                                     "-holdfast_time_end 0.3 -snes_max_it 200 -snes_rtol 1e-10 "
                                     "-holdfast_stall_iterations 0 -vof_hric_smoothing 0 " +
                                     std::string(p ? "-holdfast_globals_coupling partitioned "
                                                     "-holdfast_globals_relaxation 0.4"
                                                   : "")));
    const test::Table series = test::LoadTable(kOut + "/series.csv");
    angle[p] = series.rows.back()[series.column("roll_angle_deg")];
    iterations[p] = 0;
    for (const auto &row : series.rows) iterations[p] += (int)row[series.column("newton_its")];
  }
  PetscPrintf(PETSC_COMM_WORLD,
              "roll angle at 0.3 s: monolithic %.9f deg (%d iterations), partitioned %.9f deg (%d)\n",
              angle[0], iterations[0], angle[1], iterations[1]);
  EXPECT_NEAR(angle[1], angle[0], 1e-6);       // measured 3e-7 deg
  EXPECT_GT(iterations[1], 2 * iterations[0]); // measured 73 against 34 iterations
}

TEST(Hull, SlackTankHeelsWithTheFreeSurfaceCorrection) {
  // A 10 x 4 m tank, water 2 m deep (20 t/m), in a hull of 60 t/m with GM 4 m under M_h = 26 827 N m/m.
  // The free surface stays level as the hull heels: its water's centre of gravity moves by i tan(theta)/A,
  // i = b^3/12, and the ship heels to asin(M_h / (g (Delta GM - rho_w i))) = 1.0002 deg, where GM alone
  // gives 0.65 deg. Viscous water (100 Pa s) and critical roll damping settle the slosh; the static
  // answer does not depend on them.
  const double delta = 6e4, gm = 4, rho = 1000, b = 10, g = 9.81, M = 26827, i = b * b * b / 12;
  const double exact = std::asin(M / (g * (delta * gm - rho * i))) * 180 / M_PI;
  auto sim = test::Scene(
      "-holdfast_physics free-surface -dm_plex_box_faces 40,16 -dm_plex_box_upper 10,4 "
      "-ic_water_level 2 -vof_viscosity_water 100 -frame_roll_centre 5,4 -hull_roll "
      "-hull_displacement 6e4 -hull_gm 4 -hull_radius_of_gyration 4 -hull_heeling_moment 26827 "
      "-hull_damping_ratio 1 -holdfast_dt 0.2 -holdfast_time_end 30 -pc_type lu -holdfast_output " +
      kOut + " -holdfast_output_interval 0");
  const test::Table series = test::LoadTable(kOut + "/series.csv");
  double sum = 0;
  int n = 0;
  for (const auto &row : series.rows)
    if (row[series.column("time_s")] >= 20) {
      sum += row[series.column("roll_angle_deg")];
      ++n;
    }
  const double heel = sum / n;
  PetscPrintf(PETSC_COMM_WORLD,
              "slack tank: heel %.5f deg over 20-30 s against %.5f deg (%.2e); GM alone %.4f deg\n", heel,
              exact, heel / exact - 1, std::asin(M / (g * delta * gm)) * 180 / M_PI);
  EXPECT_LT(std::fabs(heel / exact - 1), 2e-3); // measured 1e-4 (the slosh's slow drift reaches 1e-3 by 60 s)
}
