// The AD Jacobian is the derivative of the residual: J v against central differences of F along a
// random direction v, on Cartesian and distorted meshes, single- and two-phase, on any rank count.
#include "../support/Scene.hpp"
#include "models/Registry.hpp"
#include <cmath>
#include <gtest/gtest.h>

using namespace holdfast;

namespace {

const std::string kCavity =
    "-dm_plex_box_faces 12,10 -flow_density 1 -flow_viscosity 0.01 -bc_top_velocity 1,0 "
    "-holdfast_dt 0.2 -holdfast_time_end 0.6 -holdfast_output out/test_jacobian -pc_type lu ";
const std::string kColumn =
    "-holdfast_physics free-surface -dm_plex_box_faces 12,8 -dm_plex_box_upper 0.285,0.171 "
    "-ic_water_box 0,0.057,0,0.114 -ic_velocity 0.05,0.02 -holdfast_dt 1e-3 -holdfast_time_end 0.004 "
    "-holdfast_output out/test_jacobian -pc_type lu ";

// A smooth, nonuniform scalar field for the test physics' initial states.
double SmoothScalar(const double *x) {
  return 1 + 0.3 * std::sin(3 * x[0]) * std::cos(2 * x[1]);
}

// A physics made to reach every path of the globals through the assembler: a scalar phi and two global
// unknowns a that enter the face differences (so the gradients), the interior and boundary fluxes, the
// cell residual (with their rates), and a sum over the cells, a sum over the boundary faces (reading the
// gradients, so their neighbours) and a part of their own (an ODE) in the global rows.
// None of it is physics; each term is smooth and nonlinear, so a missing chain-rule path shows.
class GlobalCoupling : public PhysicsT<GlobalCoupling> {
public:
  static PetscErrorCode create(MPI_Comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
    auto m = std::make_unique<GlobalCoupling>();
    m->layout_.dim = mesh.dim;
    m->layout_.add("phi", 1, FieldRole::Fraction);
    m->layout_.addGlobal("a", 2, false);
    *physics = std::move(m);
    return 0;
  }
  const Layout &layout() const override { return layout_; }
  int numGradients() const override { return 1; }
  bool boundaryInGradient(int, int) const override { return true; }
  void initialState(const CellGeom &c, double *U) const override { U[0] = SmoothScalar(c.x); }
  void initialGlobals(double *G) const override {
    G[0] = 0.7;
    G[1] = -0.4;
  }
  template <class S>
  void faceDifferencesT(const FaceGeom &f, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                        const S *G, const StepContext &, S *d) const {
    d[0] = UR[0] - UL[0] + G[0] * G[1] * f.d[0] + G[1] * f.d[1];
  }
  template <class S>
  void boundaryDifferencesT(const FaceGeom &f, const CellGeom &, const S *UP, const S *G, const StepContext &,
                            S *d) const {
    d[0] = std::sin(f.x[0]) * (1.0 + G[0] * G[0]) - UP[0];
  }
  template <class S>
  void interiorFluxT(const FaceGeom &f, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                     const S *QL, const S *QR, const S *G, const StepContext &, S *F) const {
    const S uf = 0.5 * (UL[0] + UR[0]), qf = (1 - f.lambda) * QL[0] + f.lambda * QR[0];
    F[0] = f.area * ((G[0] * f.n[0] + G[1] * f.n[1]) * uf * uf - 0.1 * (UR[0] - UL[0]) / f.dist +
                     0.05 * G[1] * qf * f.n[0]);
  }
  template <class S>
  void boundaryFluxT(const FaceGeom &f, const CellGeom &, const S *UP, const S *QP, const S *G,
                     const StepContext &, S *F) const {
    F[0] = f.area * ((G[0] * f.n[0] + G[1] * f.n[1]) * UP[0] + 0.05 * G[0] * QP[1]);
  }
  template <class S>
  void cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *Q, const S *G, const S *Gdot,
                     const StepContext &, S *R) const {
    R[0] = c.volume * (Udot[0] + G[0] * U[0] * U[0] + 0.1 * Q[0] * G[1] + Q[1] + 0.2 * Gdot[1] * U[0]);
  }
  template <class S> void globalResidualT(const S *G, const S *Gdot, const StepContext &, S *RG) const {
    RG[0] += Gdot[0] - G[1];
    RG[1] += Gdot[1] * (1.0 + G[0] * G[0]) + 0.3 * G[1];
  }
  template <class S>
  void cellGlobalResidualT(const CellGeom &c, const S *U, const S *G, const StepContext &, S *RG) const {
    RG[0] += c.volume * (U[0] * U[0] + G[0]);
    RG[1] += c.volume * (G[1] * G[0] * U[0] + G[1]);
  }
  template <class S>
  void boundaryGlobalResidualT(const FaceGeom &f, const CellGeom &, const S *UP, const S *QP, const S *G,
                               const StepContext &, S *RG) const {
    RG[0] += f.area * UP[0] * G[1];
    RG[1] += f.area * (UP[0] * UP[0] * (1.0 + G[0]) + 0.3 * QP[0] * QP[1] * G[1]);
  }

private:
  Layout layout_;
};

// A leader whose face flux reads a follower's gradient, with the follower marked one anyway: the
// followers' Jacobian, whose AD pass seeds the followers' columns only, must still see that row's
// derivative by them (through the gradient's chain rule) and stop the run naming both fields.
class LeaderReadsAFollower : public PhysicsT<LeaderReadsAFollower> {
public:
  static PetscErrorCode create(MPI_Comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
    auto m = std::make_unique<LeaderReadsAFollower>();
    m->layout_.dim = m->dim_ = mesh.dim;
    m->layout_.add("lead", 1, FieldRole::Fraction);
    m->layout_.add("trail", 1, FieldRole::Material);
    m->layout_.follow();
    *physics = std::move(m);
    return 0;
  }
  const Layout &layout() const override { return layout_; }
  int numGradients() const override { return 2; }
  bool boundaryInGradient(int, int) const override { return true; }
  void initialState(const CellGeom &c, double *U) const override {
    U[0] = SmoothScalar(c.x);
    U[1] = 0.5 + 0.2 * std::cos(4 * c.x[0] + c.x[1]);
  }
  template <class S>
  void faceDifferencesT(const FaceGeom &, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                        const S *, const StepContext &, S *d) const {
    for (int k = 0; k < 2; ++k) d[k] = UR[k] - UL[k];
  }
  template <class S>
  void boundaryDifferencesT(const FaceGeom &, const CellGeom &, const S *UP, const S *, const StepContext &,
                            S *d) const {
    for (int k = 0; k < 2; ++k) d[k] = 0.5 - UP[k];
  }
  template <class S>
  void interiorFluxT(const FaceGeom &f, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                     const S *QL, const S *QR, const S *, const StepContext &, S *F) const {
    S trailNormal = 0.0; // the follower's face gradient along the normal
    for (int k = 0; k < dim_; ++k)
      trailNormal += ((1 - f.lambda) * QL[dim_ + k] + f.lambda * QR[dim_ + k]) * f.n[k];
    F[0] = f.area * (-0.1 * (UR[0] - UL[0]) / f.dist + 0.05 * trailNormal);
    F[1] = f.area * (-0.1 * (UR[1] - UL[1]) / f.dist);
  }
  template <class S>
  void boundaryFluxT(const FaceGeom &, const CellGeom &, const S *, const S *, const S *, const StepContext &,
                     S *F) const {
    F[0] = 0.0;
    F[1] = 0.0;
  }
  template <class S>
  void cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *, const S *, const S *,
                     const StepContext &, S *R) const {
    R[0] = c.volume * (Udot[0] + U[0] * U[0]);
    R[1] = c.volume * (Udot[1] + U[1] - U[0]); // a follower may read the leaders
  }

private:
  Layout layout_;
  int dim_ = 2;
};

// A scalar whose face flux and cell residual read the cells' values directly and, with Gradients, the
// reconstructed gradient too, in terms of their own (whose derivatives by the values, the gradients held,
// are zero). The compact block (CompactBlock) of the first is then the whole Jacobian of the second.
template <bool Gradients> class CompactProbe : public PhysicsT<CompactProbe<Gradients>> {
public:
  static PetscErrorCode create(MPI_Comm, const Mesh &mesh, std::unique_ptr<Physics> *physics) {
    auto m = std::make_unique<CompactProbe>();
    m->layout_.dim = mesh.dim;
    m->layout_.add("phi", 1, FieldRole::Fraction);
    *physics = std::move(m);
    return 0;
  }
  const Layout &layout() const override { return layout_; }
  int numGradients() const override { return 1; }
  bool boundaryInGradient(int, int) const override { return true; }
  void initialState(const CellGeom &c, double *U) const override { U[0] = SmoothScalar(c.x); }
  template <class S>
  void faceDifferencesT(const FaceGeom &, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                        const S *, const StepContext &, S *d) const {
    d[0] = UR[0] - UL[0];
  }
  template <class S>
  void boundaryDifferencesT(const FaceGeom &f, const CellGeom &, const S *UP, const S *, const StepContext &,
                            S *d) const {
    d[0] = std::sin(f.x[0]) - UP[0];
  }
  template <class S>
  void interiorFluxT(const FaceGeom &f, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                     const S *QL, const S *QR, const S *, const StepContext &, S *F) const {
    const S k = 1.0 + 0.5 * (UL[0] + UR[0]) * (UL[0] + UR[0]);
    F[0] = -f.area * k * (UR[0] - UL[0]) / f.dist;
    if (Gradients) F[0] += f.area * 0.2 * ((1 - f.lambda) * QL[0] + f.lambda * QR[0]) * f.n[0];
  }
  template <class S>
  void boundaryFluxT(const FaceGeom &f, const CellGeom &, const S *UP, const S *QP, const S *,
                     const StepContext &, S *F) const {
    F[0] = f.area * 0.3 * UP[0] * UP[0];
    if (Gradients) F[0] += f.area * 0.1 * QP[1];
  }
  template <class S>
  void cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *Q, const S *, const S *,
                     const StepContext &, S *R) const {
    R[0] = c.volume * (Udot[0] + U[0] * U[0] * U[0]);
    if (Gradients) R[0] += c.volume * 0.4 * Q[0] * Q[1];
  }

private:
  Layout layout_;
};

} // namespace

TEST(Jacobian, GlobalsInEveryKernel) {
  // The globals' columns through the face differences and the gradients' chain rule, the fluxes and the
  // cells; their rows from the cells and the boundary faces.
  ASSERT_EQ(RegisterPhysics("global-coupling", GlobalCoupling::create), 0);
  auto sim =
      test::Scene("-holdfast_physics global-coupling -dm_plex_box_faces 7,5 -holdfast_mesh_distortion 0.2 "
                  "-holdfast_dt 0.1 -holdfast_time_end 0.1 -holdfast_output out/test_jacobian -pc_type lu",
                  false);
  std::vector<double> G;
  sim->assembler().globalValues(sim->solution(), &G);
  ASSERT_EQ(G.size(), 2u);
  EXPECT_EQ(G[0], 0.7); // initialGlobals reached the state
  const double e = test::JacobianError(*sim);
  PetscPrintf(PETSC_COMM_WORLD, "globals in every kernel: relative error %g\n", e);
  EXPECT_LT(e, 1e-7);
}

TEST(Jacobian, CompactBlockIsTheDerivativeWithTheGradientsHeld) {
  // The compact block of a scalar whose fluxes also read its gradient equals the exact Jacobian of the same
  // scalar without the gradient terms; the exact Jacobians of the two differ. The matrices of the two runs
  // are compared through bilinear forms w^T M v of vectors given by the cells' centres, which no
  // numbering of the cells (the ranks' partitions) changes.
  ASSERT_EQ(RegisterPhysics("compact-probe", CompactProbe<true>::create), 0);
  ASSERT_EQ(RegisterPhysics("compact-probe-direct", CompactProbe<false>::create), 0);
  const std::string scene = "-dm_plex_box_faces 9,7 -holdfast_mesh_distortion 0.2 -holdfast_dt 0.1 "
                            "-holdfast_time_end 0.1 -holdfast_output out/test_jacobian -pc_type lu "
                            "-holdfast_physics ";
  const auto weights = [](const double *x, int k) {
    return k == 0 ? std::sin(3 * x[0]) * std::cos(2 * x[1]) + x[0] : std::exp(x[1]) - 0.5 * x[0] * x[1];
  };
  double direct[2], exact[2], compact[2]; // w^T M v for (w, v) = (f0, f1) and (f1, f0)
  for (int g = 0; g < 2; ++g) {
    auto sim = test::Scene(scene + (g ? "compact-probe" : "compact-probe-direct"), false);
    TS ts = sim->ts();
    Mat A, P, C = nullptr;
    ASSERT_EQ(TSGetIJacobian(ts, &A, &P, NULL, NULL), 0);
    if (g) {
      ASSERT_EQ(sim->assembler().createCompactBlock(0, &C), 0);
    }
    Vec U = sim->solution(), Udot, f[2], Mv;
    VecDuplicate(U, &Udot);
    VecDuplicate(U, &Mv);
    VecSet(Udot, 0.3);
    ASSERT_EQ(Simulation::IJacobian(ts, 0.0, U, Udot, 10.0, A, P, sim.get()), 0);
    for (int k = 0; k < 2; ++k) {
      VecDuplicate(U, &f[k]);
      PetscScalar *a;
      VecGetArray(f[k], &a);
      for (PetscInt c = 0; c < sim->mesh().numCells; ++c)
        if (sim->assembler().ownedIndex(c) >= 0)
          a[sim->assembler().ownedIndex(c)] = weights(sim->mesh().cells[c].x, k);
      VecRestoreArray(f[k], &a);
    }
    for (int k = 0; k < 2; ++k) {
      MatMult(A, f[1 - k], Mv);
      VecDot(f[k], Mv, g ? &exact[k] : &direct[k]);
      if (!g) continue;
      MatMult(C, f[1 - k], Mv);
      VecDot(f[k], Mv, &compact[k]);
    }
    for (Vec *w : {&Udot, &Mv, &f[0], &f[1]}) VecDestroy(w);
    MatDestroy(&C);
  }
  for (int k = 0; k < 2; ++k) {
    PetscPrintf(PETSC_COMM_WORLD, "compact block: w^T C v = %.15g, w^T J_direct v = %.15g, w^T J v = %.15g\n",
                compact[k], direct[k], exact[k]);
    EXPECT_NEAR(compact[k], direct[k], 1e-14 * std::abs(direct[k]));       // the same sums, in another order
    EXPECT_GT(std::abs(exact[k] - direct[k]), 1e-3 * std::abs(direct[k])); // the gradient terms are there
  }
}

TEST(Jacobian, CavityEveryConvectionScheme) {
  for (const char *scheme : {"uds", "cds", "blend", "quick"}) {
    auto sim = test::Scene(kCavity + "-flow_convection " + scheme);
    EXPECT_LT(test::JacobianError(*sim), 1e-7) << scheme;
  }
}

TEST(Jacobian, CavityDistortedMesh) {
  auto sim = test::Scene(kCavity + "-holdfast_mesh_distortion 0.25 -flow_convection quick");
  EXPECT_LT(test::JacobianError(*sim), 1e-7);
}

TEST(Jacobian, FreeSurfaceUpwindAndHric) {
  // HRIC and upwinding are piecewise smooth: away from their switches the derivative is exact too.
  // (A central water fraction is unbounded, so the collapse is not run with it.) The initial drift
  // keeps every face flux away from the switches.
  for (const char *scheme : {"upwind", "hric"}) {
    auto sim = test::Scene(kColumn + "-vof_scheme " + scheme);
    const double e = test::JacobianError(*sim);
    PetscPrintf(PETSC_COMM_WORLD, "free surface, %s: relative error %g\n", scheme, e);
    // Upwind is exact to round-off. HRIC is not differentiable in cells of exactly uniform fraction
    // (c_A = c_U: every branch gives the same value but a different slope); there AD takes the
    // upwind slope, a finite difference a mix, whatever its step (the error does not shrink with eps).
    EXPECT_LT(e, std::string(scheme) == "upwind" ? 1e-7 : 2e-3) << scheme;
  }
}

TEST(Jacobian, PressureOutletAndInlet) {
  // Central convection: in a channel the cross-stream fluxes sit at the upwind switch (zero).
  auto sim = test::Scene("-flow_convection cds -dm_plex_box_faces 12,6 -dm_plex_box_upper 2,1 -flow_density "
                         "1 -flow_viscosity 0.02 "
                         "-bc_left_type inlet -bc_left_velocity 1,0 -bc_right_type outlet -holdfast_dt 0.1 "
                         "-holdfast_time_end 0.3 -holdfast_output out/test_jacobian -pc_type lu");
  EXPECT_LT(test::JacobianError(*sim), 1e-7);
  // The flow reversed: drawn in through the outlet, which takes the inflow's dynamic pressure from its own
  // (-bc_right_total_pressure): p - rho u_n^2 / 2 where u_n < 0.
  sim = test::Scene("-flow_convection cds -dm_plex_box_faces 12,6 -dm_plex_box_upper 2,1 -flow_density 1 "
                    "-flow_viscosity 0.02 -bc_left_type inlet -bc_left_velocity -1,0 -bc_right_type outlet "
                    "-bc_right_total_pressure -holdfast_dt 0.1 -holdfast_time_end 0.3 -holdfast_output "
                    "out/test_jacobian -pc_type lu");
  const double e = test::JacobianError(*sim);
  PetscPrintf(PETSC_COMM_WORLD, "inflow through a total-pressure outlet: relative error %g\n", e);
  EXPECT_LT(e, 1e-8); // measured 1.4e-9
}

TEST(Jacobian, PorousFormulations) {
  // A porous block (Forchheimer resistance, a porosity jump smoothed over one cell on one side) in
  // the lid-driven cavity: the resistance, the 1/n scalings and the Rhie-Chow coefficient.
  for (const char *form : {"f1", "f2", "f3"}) {
    auto sim = test::Scene(kCavity + "-flow_convection cds -porous_formulation " + form +
                           " -porous_zone0_box 0.3,0.7,0.2,0.6 -porous_zone0_porosity 0.4"
                           " -porous_zone0_linear 2 -porous_zone0_quadratic 5 -porous_smoothing 0.1");
    const double e = test::JacobianError(*sim);
    PetscPrintf(PETSC_COMM_WORLD, "porous %s: relative error %g\n", form, e);
    EXPECT_LT(e, 1e-7) << form;
  }
}

TEST(Jacobian, GranularSoil) {
  // A soil column in air (thesis ch. 3): viscosity from the Drucker-Prager yield stress of the cell
  // pressure over the strain rate of its velocity gradient, Papanastasiou-regularised, blended by the
  // arctan rule with harmonic face viscosities and Rhie-Chow coefficients. lambda_dot = |eps| has a kink
  // at eps = 0 that only the strain-rate floor smooths, and a nearly rigid cell's strain rate is far
  // below what a difference quotient's step changes it by; so the floor is raised here, to 1e-2 1/s with
  // m_c = 1e-2 s (m_c lambda_dot ~ 1e-4: the series branch; the advective displacement carried by the
  // elliptic solid velocity) and to 1 1/s with m_c = 1e2 s (the exponential branch, the conservative
  // displacement carried by c_S v). unit_closures checks the closures' derivatives at lambda_dot ~ 1e-7 1/s
  // and ~1 1/s. The last regime takes each face's viscosity from the face's own pressure and strain rate.
  for (const char *regime : {"-granular_mc 1e-2 -granular_strain_rate_floor 1e-2 -granular_displacement "
                             "-granular_displacement_velocity elliptic -granular_displacement_form advective "
                             "-granular_plastic_strain -holdfast_followers coupled",
                             "-granular_mc 1e2 -granular_strain_rate_floor 1 -granular_displacement "
                             "-holdfast_followers coupled",
                             "-granular_mc 1e2 -granular_strain_rate_floor 1 -flow_face_viscosity face"}) {
    auto sim =
        test::Scene("-holdfast_physics granular -dm_plex_box_faces 12,8 -dm_plex_box_upper 0.6,0.2 "
                    "-ic_soil_box 0,0.2,0,0.1 -ic_velocity 0.05,0.02 -vof_scheme upwind "
                    "-vof_interpolation arctan -vof_interpolation_steepness 25 -vof_interpolation_shift "
                    "-0.45 -granular_friction_angle 19.8 -granular_cohesion 10 -bc_top_type outlet "
                    "-bc_right_type outlet -holdfast_dt 1e-4 -holdfast_time_end 3e-4 -holdfast_output "
                    "out/test_jacobian -pc_type lu -pc_factor_mat_solver_type mumps " +
                    std::string(regime));
    const double e = test::JacobianError(*sim);
    PetscPrintf(PETSC_COMM_WORLD, "granular %s: relative error %g\n", regime, e);
    EXPECT_LT(e, 1e-6) << regime;
  }
}

TEST(Jacobian, GranularSoil3DWithEllipticSolidVelocity) {
  // The 3D soil with the displacement carried by the elliptic solid velocity: 11 unknowns a cell, 94
  // derivatives a face, more than ADReal holds, so the Jacobian comes from ADRealWide. (The regime of the
  // first 2D case above.)
  auto sim =
      test::Scene("-holdfast_physics granular -dm_plex_dim 3 -dm_plex_box_faces 5,3,4 "
                  "-dm_plex_box_upper 0.6,0.2,0.2 -ic_soil_box 0,0.2,0,0.2,0,0.1 -ic_velocity 0.05,0.01,0.02 "
                  "-vof_scheme upwind -vof_interpolation arctan -vof_interpolation_steepness 25 "
                  "-vof_interpolation_shift -0.45 -granular_friction_angle 19.8 -granular_cohesion 10 "
                  "-bc_top_type outlet -holdfast_dt 1e-4 -holdfast_time_end 2e-4 -holdfast_output "
                  "out/test_jacobian -pc_type lu -pc_factor_mat_solver_type mumps -granular_mc 1e-2 "
                  "-granular_strain_rate_floor 1e-2 -granular_displacement -granular_displacement_velocity "
                  "elliptic -granular_displacement_form advective -holdfast_followers coupled");
  EXPECT_EQ(sim->physics().layout().components, 11);
  const double e = test::JacobianError(*sim);
  PetscPrintf(PETSC_COMM_WORLD, "granular 3D, elliptic solid velocity: relative error %g\n", e);
  EXPECT_LT(e, 1e-6);
}

TEST(Jacobian, MeanPressureLevelGlobalRowAndColumn) {
  // The multiplier of -flow_pressure_level mean: its column in every continuity row and its dense row.
  for (const std::string &scene : {kCavity + "-flow_convection quick", kColumn + "-vof_scheme upwind"}) {
    auto sim = test::Scene(scene + " -flow_pressure_level mean -pc_factor_mat_solver_type mumps");
    EXPECT_EQ(sim->physics().layout().globals, 1);
    const double e = test::JacobianError(*sim);
    PetscPrintf(PETSC_COMM_WORLD, "mean pressure level: relative error %g\n", e);
    EXPECT_LT(e, 1e-7);
  }
}

TEST(Jacobian, OneRingPreconditioningMatrixSumsTheSecondRingIntoTheFirst) {
  // -holdfast_pc_stencil one-ring: the exact Jacobian stays the operator; the preconditioning matrix
  // holds each row's entries on the cell and its face neighbours, with every second-ring entry added to
  // the neighbour it reaches the row through. So each row sums, over each component's columns, to the
  // exact Jacobian's sum, on the ring's pattern, and differs from the exact matrix elsewhere.
  auto sim = test::Scene("-holdfast_physics granular -dm_plex_box_faces 12,8 -dm_plex_box_upper 0.6,0.2 "
                         "-ic_soil_box 0,0.2,0,0.1 -ic_velocity 0.05,0.02 -granular_friction_angle 19.8 "
                         "-granular_cohesion 10 -granular_displacement -bc_top_type outlet -holdfast_dt 1e-4 "
                         "-holdfast_time_end 2e-4 -holdfast_output out/test_jacobian -ksp_type gmres "
                         "-ksp_rtol 1e-10 -pc_type lu -pc_factor_mat_solver_type mumps "
                         "-holdfast_pc_stencil one-ring -holdfast_followers coupled",
                         false);
  TS ts = sim->ts();
  Mat J, P;
  ASSERT_EQ(TSGetIJacobian(ts, &J, &P, NULL, NULL), 0);
  ASSERT_NE(J, P);
  Vec U = sim->solution(), Udot, v, Jv, Pv;
  VecDuplicate(U, &Udot);
  VecDuplicate(U, &v);
  VecDuplicate(U, &Jv);
  VecDuplicate(U, &Pv);
  VecSet(Udot, 0.0);
  PetscReal t, dt;
  TSGetTime(ts, &t);
  TSGetTimeStep(ts, &dt);
  ASSERT_EQ(Simulation::IJacobian(ts, t, U, Udot, 1.0 / dt, J, P, sim.get()), 0);
  Assembler &as = sim->assembler();
  const Mesh &mesh = sim->mesh();
  const int nc = sim->physics().layout().components;
  PetscReal nJ, nDiff;
  for (int j = 0; j < nc; ++j) { // the columns of component j
    VecSet(v, 0.0);
    PetscScalar *a;
    VecGetArray(v, &a);
    for (PetscInt c = 0; c < mesh.numCells; ++c)
      if (as.ownedIndex(c) >= 0) a[as.ownedIndex(c) + j] = 1.0;
    VecRestoreArray(v, &a);
    MatMult(J, v, Jv);
    MatMult(P, v, Pv);
    VecNorm(Jv, NORM_2, &nJ);
    VecAXPY(Pv, -1.0, Jv);
    VecNorm(Pv, NORM_2, &nDiff);
    EXPECT_LT(nDiff, 1e-12 * nJ) << "component " << j;
  }
  PetscRandom rnd;
  PetscRandomCreate(PETSC_COMM_WORLD, &rnd);
  VecSetRandom(v, rnd);
  PetscRandomDestroy(&rnd);
  MatMult(J, v, Jv);
  MatMult(P, v, Pv);
  VecNorm(Jv, NORM_2, &nJ);
  VecAXPY(Pv, -1.0, Jv);
  VecNorm(Pv, NORM_2, &nDiff);
  PetscPrintf(PETSC_COMM_WORLD, "one-ring matrix: |(J - P) v| / |J v| = %g for a random v\n", nDiff / nJ);
  EXPECT_GT(nDiff, 1e-3 * nJ); // the second ring is there, and moved
  double ring = 0;
  for (PetscInt c = 0; c < mesh.numCells; ++c)
    if (as.ownedIndex(c) >= 0) ring += (double)nc * nc * (1 + as.neighbours(c).size());
  MPI_Allreduce(MPI_IN_PLACE, &ring, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  MatInfo iJ, iP;
  MatGetInfo(J, MAT_GLOBAL_SUM, &iJ);
  MatGetInfo(P, MAT_GLOBAL_SUM, &iP);
  PetscPrintf(PETSC_COMM_WORLD, "one-ring matrix: %g entries, exact Jacobian %g\n", iP.nz_used, iJ.nz_used);
  EXPECT_EQ(iP.nz_used, ring);
  EXPECT_GT(iJ.nz_used, 1.5 * ring);
  for (Vec *w : {&Udot, &v, &Jv, &Pv}) VecDestroy(w);
}

TEST(Jacobian, FollowersSplitOffKeepEachPartExact) {
  // -holdfast_followers after (the default where fields are followers: here the displacement, its
  // elliptic solid velocity and the accumulated plastic strain): Newton's matrix holds the leaders' rows over
  // the leaders' columns and the identity in the followers' rows, and the followers' own matrix their rows
  // over their columns. Each part is the residual's derivative: J v against central differences of F along a
  // random v, on the leaders' rows for v on every unknown (a leader reads no follower), on the followers'
  // rows for v on the followers only.
  auto sim = test::Scene("-holdfast_physics granular -dm_plex_box_faces 12,8 -dm_plex_box_upper 0.6,0.2 "
                         "-ic_soil_box 0,0.2,0,0.1 -ic_velocity 0.05,0.02 -vof_scheme upwind "
                         "-vof_interpolation arctan -vof_interpolation_steepness 25 -vof_interpolation_shift "
                         "-0.45 -granular_friction_angle 19.8 -granular_cohesion 10 -bc_top_type outlet "
                         "-holdfast_dt 1e-4 -holdfast_time_end 2e-4 -holdfast_output out/test_jacobian "
                         "-pc_type lu -pc_factor_mat_solver_type mumps -granular_mc 1e-2 "
                         "-granular_strain_rate_floor 1e-2 -granular_displacement "
                         "-granular_displacement_velocity elliptic -granular_plastic_strain",
                         false);
  ASSERT_TRUE(sim->followersAfter());
  TS ts = sim->ts();
  Vec U = sim->solution(), Udot, v, vf, mask, Jv, D;
  for (Vec *w : {&Udot, &v, &vf, &mask, &Jv, &D}) VecDuplicate(U, w);
  PetscRandom rnd;
  PetscRandomCreate(PETSC_COMM_WORLD, &rnd);
  PetscRandomSetSeed(rnd, 4321);
  PetscRandomSeed(rnd);
  VecSetRandom(v, rnd);
  VecSetRandom(Udot, rnd);
  PetscRandomDestroy(&rnd);
  // mask: 1 on the followers' entries
  const Layout &L = sim->physics().layout();
  Assembler &as = sim->assembler();
  VecSet(mask, 0.0);
  PetscScalar *m;
  VecGetArray(mask, &m);
  for (const FieldInfo &f : L.fields)
    for (PetscInt c = 0; c < sim->mesh().numCells && f.follower; ++c)
      if (as.ownedIndex(c) >= 0)
        for (int k = 0; k < f.components; ++k) m[as.ownedIndex(c) + f.offset + k] = 1.0;
  VecRestoreArray(mask, &m);
  PetscReal t, dt, followers;
  TSGetTime(ts, &t);
  TSGetTimeStep(ts, &dt);
  VecSum(mask, &followers);
  EXPECT_EQ(followers, 5.0 * 12 * 8);
  const double shift = 1.0 / dt;
  auto maskedNorm = [&](Vec x, bool onFollowers) { // |x| on the followers' entries or on the others'
    Vec y;
    VecDuplicate(x, &y);
    VecPointwiseMult(y, x, mask);
    if (!onFollowers) VecAYPX(y, -1.0, x);
    PetscReal n;
    VecNorm(y, NORM_2, &n);
    VecDestroy(&y);
    return n;
  };
  Mat J;
  TSGetIJacobian(ts, &J, NULL, NULL, NULL);
  ASSERT_EQ(Simulation::IJacobian(ts, t, U, Udot, shift, J, J, sim.get()), 0);
  MatMult(J, v, Jv);
  test::ResidualDerivative(*sim, t, dt, U, Udot, v, D);
  const double leaders = maskedNorm(Jv, false);
  VecAXPY(D, -1.0, Jv);
  const double leadersError = maskedNorm(D, false) / leaders;
  VecAXPY(Jv, -1.0, v);
  const double identityError = maskedNorm(Jv, true) / maskedNorm(v, true);
  Mat Jf;
  ASSERT_EQ(as.createMatrix(&Jf, Assembler::Stencil::Exact, Assembler::Part::Followers), 0);
  ASSERT_EQ(sim->evaluateJacobian(t, dt, shift, U, Udot, nullptr, nullptr, 0, -1, Jf), 0);
  VecPointwiseMult(vf, v, mask);
  MatMult(Jf, vf, Jv);
  test::ResidualDerivative(*sim, t, dt, U, Udot, vf, D);
  const double followersNorm = maskedNorm(Jv, true);
  VecAXPY(D, -1.0, Jv);
  const double followersError = maskedNorm(D, true) / followersNorm;
  PetscPrintf(PETSC_COMM_WORLD,
              "followers split off: leaders' rows %g, followers' identity %g, followers' own matrix %g\n",
              leadersError, identityError, followersError);
  EXPECT_LT(leadersError, 1e-8); // measured 5.7e-10
  EXPECT_LT(identityError, 1e-15);
  EXPECT_LT(followersError, 1e-8); // measured 1.9e-10
  EXPECT_GT(followersNorm, 0.0);
  MatDestroy(&Jf);
  for (Vec *w : {&Udot, &v, &vf, &mask, &Jv, &D}) VecDestroy(w);
}

TEST(Jacobian, FollowersContractViolationStopsTheRun) {
  ASSERT_EQ(RegisterPhysics("leader-reads-a-follower", LeaderReadsAFollower::create), 0);
  auto sim = test::Scene("-holdfast_physics leader-reads-a-follower -dm_plex_box_faces 6,5 -holdfast_dt 0.1 "
                         "-holdfast_time_end 0.1 -holdfast_output out/test_jacobian -pc_type lu",
                         false);
  ASSERT_TRUE(sim->followersAfter());
  TS ts = sim->ts();
  Vec U = sim->solution(), Udot;
  VecDuplicate(U, &Udot);
  VecSet(Udot, 0.0);
  Mat Jf;
  ASSERT_EQ(sim->assembler().createMatrix(&Jf, Assembler::Stencil::Exact, Assembler::Part::Followers), 0);
  PetscReal t, dt;
  TSGetTime(ts, &t);
  TSGetTimeStep(ts, &dt);
  PetscPushErrorHandler(PetscReturnErrorHandler, NULL); // the expected error, without its traceback
  const PetscErrorCode ierr = sim->evaluateJacobian(t, dt, 1.0 / dt, U, Udot, nullptr, nullptr, 0, -1, Jf);
  PetscPopErrorHandler();
  EXPECT_EQ(ierr, PETSC_ERR_ARG_INCOMP);
  char *message = nullptr;
  PetscErrorMessage(ierr, NULL, &message);
  const std::string text = message ? message : "";
  PetscPrintf(PETSC_COMM_WORLD, "the contract check: %s\n", text.c_str());
  EXPECT_NE(text.find("Field trail is a follower"), std::string::npos);
  EXPECT_NE(text.find("the equation of lead reads it"), std::string::npos);
  MatDestroy(&Jf);
  VecDestroy(&Udot);
}
