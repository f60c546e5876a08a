// The linear stall test (-holdfast_linear_stall_iterations): GMRES(10) on the cyclic shift of n = 200
// unknowns, whose Krylov spaces of fewer than n dimensions hold no better iterate than zero for b = e_1,
// makes no progress; the test ends that solve after its window, where -ksp_max_it alone lets it run to the
// cap. A solve that converges slowly (the shifted 1D Laplacian, unpreconditioned) takes the same iterations
// with it as without it, to the same solution.
#include "holdfast/LinearStallTest.hpp"
#include <gtest/gtest.h>

using namespace holdfast;

namespace {

constexpr PetscInt kN = 200;

Mat CyclicShift() {
  Mat A;
  MatCreateSeqAIJ(PETSC_COMM_SELF, kN, kN, 1, NULL, &A);
  for (PetscInt i = 0; i < kN; ++i) MatSetValue(A, i, (i + 1) % kN, 1.0, INSERT_VALUES);
  MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY);
  return A;
}

Mat Laplacian(PetscReal shift) {
  Mat A;
  MatCreateSeqAIJ(PETSC_COMM_SELF, kN, kN, 3, NULL, &A);
  for (PetscInt i = 0; i < kN; ++i) {
    if (i > 0) MatSetValue(A, i, i - 1, -1.0, INSERT_VALUES);
    if (i < kN - 1) MatSetValue(A, i, i + 1, -1.0, INSERT_VALUES);
    MatSetValue(A, i, i, 2.0 + shift, INSERT_VALUES);
  }
  MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY);
  return A;
}

struct Outcome {
  KSPConvergedReason reason;
  PetscInt iterations;
  PetscReal solutionNorm;
};

// GMRES(10), unpreconditioned, rtol 1e-8, at most 1000 iterations, on A x = e_1.
Outcome Solve(Mat A, PetscInt window) {
  KSP ksp;
  KSPCreate(PETSC_COMM_SELF, &ksp);
  KSPSetOperators(ksp, A, A);
  KSPSetType(ksp, KSPGMRES);
  KSPGMRESSetRestart(ksp, 10);
  PC pc;
  KSPGetPC(ksp, &pc);
  PCSetType(pc, PCNONE);
  KSPSetTolerances(ksp, 1e-8, PETSC_DEFAULT, PETSC_DEFAULT, 1000);
  EXPECT_EQ(AddLinearStallTest(ksp, window), 0);
  Vec b, x;
  MatCreateVecs(A, &x, &b);
  VecSet(b, 0.0);
  VecSetValue(b, 0, 1.0, INSERT_VALUES);
  VecAssemblyBegin(b);
  VecAssemblyEnd(b);
  KSPSolve(ksp, b, x);
  Outcome o;
  KSPGetConvergedReason(ksp, &o.reason);
  KSPGetIterationNumber(ksp, &o.iterations);
  VecNorm(x, NORM_2, &o.solutionNorm);
  VecDestroy(&b), VecDestroy(&x), KSPDestroy(&ksp);
  return o;
}

} // namespace

TEST(LinearStallTest, EndsAStalledSolveAfterItsWindow) {
  Mat A = CyclicShift();
  const Outcome capped = Solve(A, 0), stalled = Solve(A, 25);
  EXPECT_EQ(capped.reason, KSP_DIVERGED_ITS);
  EXPECT_EQ(capped.iterations, 1000);
  EXPECT_EQ(stalled.reason, KSP_DIVERGED_ITS);
  EXPECT_EQ(stalled.iterations, 25); // the first iterate whose norm can be compared 25 iterations back
  MatDestroy(&A);
}

TEST(LinearStallTest, LeavesAConvergingSolveAsItIs) {
  // GMRES(10) on the unpreconditioned 1D Laplacian, shifted by 0.01, converges slowly but steadily.
  Mat A = Laplacian(0.01);
  const Outcome plain = Solve(A, 0), tested = Solve(A, 25);
  EXPECT_GT(plain.reason, 0);
  EXPECT_GT(plain.iterations, 10 * 25); // ten windows
  EXPECT_EQ(tested.reason, plain.reason);
  EXPECT_EQ(tested.iterations, plain.iterations);
  EXPECT_EQ(tested.solutionNorm, plain.solutionNorm);
  MatDestroy(&A);
}

TEST(LinearStallTest, RefusesANegativeWindow) {
  KSP ksp;
  KSPCreate(PETSC_COMM_SELF, &ksp);
  PetscPushErrorHandler(PetscReturnErrorHandler, NULL);
  EXPECT_NE(AddLinearStallTest(ksp, -1), 0);
  PetscPopErrorHandler();
  KSPDestroy(&ksp);
}
