// The preconditioner kept across Newton iterations and solves (-holdfast_pc_reuse_its): a sequence of
// solves of F(x) = A x + x^3 - b, A the 1D Laplacian (n = 100), b growing by 5 % a solve, as time steps
// would. Newton on LU factors kept while GMRES needs fewer than N iterations on them reaches the same
// solutions as Newton on fresh factors at every iterate, with fewer factorisations (counted by PETSc's
// log), and no linear solve runs past N. A solve whose step was not accepted (a retry) starts from fresh
// factors.
#include "holdfast/PreconditionerReuse.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <string>
#include <vector>

using namespace holdfast;

namespace {

constexpr PetscInt kN = 100;

struct Problem {
  double scale = 1;                     // b = scale * ones
  PreconditionerReuse *reuse = nullptr; // null: fresh factors at every Jacobian
  std::vector<bool> builtFirst;         // per solve: factors built at its first Jacobian
};

PetscErrorCode Residual(SNES, Vec X, Vec F, void *ctx) {
  const double b = static_cast<Problem *>(ctx)->scale;
  const PetscScalar *x;
  PetscScalar *f;
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(F, &f));
  for (PetscInt i = 0; i < kN; ++i) {
    const double left = i > 0 ? x[i - 1] : 0, right = i < kN - 1 ? x[i + 1] : 0;
    f[i] = 2 * x[i] - left - right + x[i] * x[i] * x[i] - b;
  }
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArray(F, &f));
  return 0;
}

PetscErrorCode Jacobian(SNES snes, Vec X, Mat J, Mat, void *ctx) {
  auto *p = static_cast<Problem *>(ctx);
  if (p->reuse) {
    PetscInt it;
    PetscCall(SNESGetIterationNumber(snes, &it));
    const PetscInt builds = p->reuse->builds();
    PetscCall(p->reuse->beforeJacobian(snes, it));
    if (it == 0) p->builtFirst.push_back(p->reuse->builds() > builds);
  }
  const PetscScalar *x;
  PetscCall(VecGetArrayRead(X, &x));
  for (PetscInt i = 0; i < kN; ++i) {
    if (i > 0) PetscCall(MatSetValue(J, i, i - 1, -1.0, INSERT_VALUES));
    if (i < kN - 1) PetscCall(MatSetValue(J, i, i + 1, -1.0, INSERT_VALUES));
    PetscCall(MatSetValue(J, i, i, 2 + 3 * x[i] * x[i], INSERT_VALUES));
  }
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  return 0;
}

double Factorisations() {
  PetscLogEvent event;
  PetscEventPerfInfo info;
  EXPECT_EQ(PetscLogEventGetId("MatLUFactorNum", &event), 0);
  EXPECT_EQ(PetscLogEventGetPerfInfo(0, event, &info), 0);
  return info.count;
}

struct Outcome {
  std::vector<std::vector<double>> solutions;
  PetscInt newton = 0;
  double factorisations = 0;
  PetscInt builds = 0;
  bool withinLimit = true; // every solve's Krylov iterations at most the limit a Newton iteration
  std::vector<bool> builtFirst;
};

// Six solves, each from the last solution; `retried` is the solve whose step is not accepted.
Outcome Solves(PetscInt reuseIts, int retried = -1) {
  Outcome run;
  EXPECT_EQ(PetscLogDefaultBegin(), 0);
  EXPECT_EQ(PetscOptionsClear(NULL), 0);
  EXPECT_EQ(PetscOptionsInsertString(NULL, "-snes_type newtonls -ksp_type gmres -pc_type lu -snes_rtol 1e-12 "
                                           "-ksp_rtol 1e-10 -snes_atol 1e-50"),
            0);
  Problem problem;
  PreconditionerReuse reuse;
  SNES snes;
  Vec X;
  Mat J;
  EXPECT_EQ(VecCreateSeq(PETSC_COMM_SELF, kN, &X), 0);
  EXPECT_EQ(MatCreateSeqAIJ(PETSC_COMM_SELF, kN, kN, 3, NULL, &J), 0);
  EXPECT_EQ(SNESCreate(PETSC_COMM_SELF, &snes), 0);
  EXPECT_EQ(SNESSetFunction(snes, NULL, Residual, &problem), 0);
  EXPECT_EQ(SNESSetJacobian(snes, J, J, Jacobian, &problem), 0);
  EXPECT_EQ(SNESSetFromOptions(snes), 0);
  if (reuseIts > 0) {
    EXPECT_EQ(reuse.setUp(snes, reuseIts), 0);
    problem.reuse = &reuse;
  }
  KSP ksp;
  EXPECT_EQ(SNESGetKSP(snes, &ksp), 0);
  EXPECT_EQ(VecSet(X, 0.0), 0);
  const double before = Factorisations();
  for (int s = 0; s < 6; ++s) {
    problem.scale = 1 + 0.05 * s;
    EXPECT_EQ(SNESSolve(snes, NULL, X), 0);
    SNESConvergedReason reason;
    PetscInt it, lin;
    EXPECT_EQ(SNESGetConvergedReason(snes, &reason), 0);
    EXPECT_GT(reason, 0);
    EXPECT_EQ(SNESGetIterationNumber(snes, &it), 0);
    EXPECT_EQ(SNESGetLinearSolveIterations(snes, &lin), 0);
    run.newton += it;
    if (reuseIts > 0 && lin > reuseIts * it) run.withinLimit = false;
    if (s != retried) reuse.stepAccepted();
    const PetscScalar *x;
    EXPECT_EQ(VecGetArrayRead(X, &x), 0);
    run.solutions.emplace_back(x, x + kN);
    EXPECT_EQ(VecRestoreArrayRead(X, &x), 0);
  }
  run.factorisations = Factorisations() - before;
  run.builds = reuse.builds();
  run.builtFirst = problem.builtFirst;
  SNESDestroy(&snes);
  MatDestroy(&J);
  VecDestroy(&X);
  return run;
}

double LargestDifference(const Outcome &a, const Outcome &b) {
  double d = 0;
  for (size_t s = 0; s < a.solutions.size(); ++s)
    for (PetscInt i = 0; i < kN; ++i) d = std::max(d, std::fabs(a.solutions[s][i] - b.solutions[s][i]));
  return d;
}

} // namespace

TEST(PreconditionerReuse, SameSolutionsWithFewerFactorisations) {
  const Outcome fresh = Solves(0), kept = Solves(5);
  PetscPrintf(PETSC_COMM_WORLD,
              "six solves: fresh factors %g factorisations, %" PetscInt_FMT
              " Newton iterations; kept %g, %" PetscInt_FMT "; largest difference %.2e\n",
              fresh.factorisations, fresh.newton, kept.factorisations, kept.newton,
              LargestDifference(fresh, kept));
  EXPECT_EQ(fresh.factorisations, fresh.newton); // PETSc's default: one a Jacobian
  EXPECT_EQ(kept.factorisations, kept.builds);   // the count it keeps is PETSc's
  EXPECT_LT(kept.factorisations, 0.5 * fresh.factorisations);
  EXPECT_LT(LargestDifference(fresh, kept), 1e-10);
}

TEST(PreconditionerReuse, NoSolvePastItsLimitAndARetryStartsFresh) {
  const Outcome tight = Solves(2), kept = Solves(5), retried = Solves(5, 2);
  // A linear solve on kept factors stops at the limit.
  EXPECT_TRUE(tight.withinLimit);
  EXPECT_TRUE(kept.withinLimit);
  EXPECT_LT(LargestDifference(tight, kept), 1e-10);
  // The fourth solve follows an unaccepted third and starts from fresh factors, where after an accepted
  // one it keeps the factors it has.
  ASSERT_EQ(kept.builtFirst.size(), 6u);
  ASSERT_EQ(retried.builtFirst.size(), 6u);
  EXPECT_TRUE(kept.builtFirst[0] && retried.builtFirst[0]);
  EXPECT_FALSE(kept.builtFirst[3]);
  EXPECT_TRUE(retried.builtFirst[3]);
  EXPECT_LT(LargestDifference(kept, retried), 1e-10);
}

TEST(PreconditionerReuse, RefusesADirectSolveWithoutKrylov) {
  ASSERT_EQ(PetscOptionsClear(NULL), 0);
  ASSERT_EQ(PetscOptionsInsertString(NULL, "-ksp_type preonly -pc_type lu"), 0);
  SNES snes;
  ASSERT_EQ(SNESCreate(PETSC_COMM_SELF, &snes), 0);
  ASSERT_EQ(SNESSetFromOptions(snes), 0);
  PreconditionerReuse reuse;
  PetscPushErrorHandler(PetscReturnErrorHandler, NULL);
  EXPECT_NE(reuse.setUp(snes, 5), 0);
  PetscPopErrorHandler();
  SNESDestroy(&snes);
}
