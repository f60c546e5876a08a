// SNES's divergence tolerance under the VI Newton, whose own convergence test leaves it out (PETSc 3.18).
// Newton on the cube root, F(x) = cbrt(x - 1), doubles the distance to the root at each full step, so
// |F| grows by 2^(1/3) an iteration: above 10 times the first residual after 10 iterations.
#include "holdfast/DivergenceTest.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <string>

using namespace holdfast;

namespace {

PetscErrorCode CubeRoot(SNES, Vec X, Vec F, void *) {
  const PetscScalar *x;
  PetscScalar *f;
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(F, &f));
  f[0] = std::cbrt(x[0] - 1);
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArray(F, &f));
  return 0;
}

PetscErrorCode CubeRootSlope(SNES, Vec X, Mat J, Mat, void *) {
  const PetscScalar *x;
  PetscCall(VecGetArrayRead(X, &x));
  const PetscScalar slope = 1 / (3 * std::cbrt((x[0] - 1) * (x[0] - 1)));
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(MatSetValue(J, 0, 0, slope, INSERT_VALUES));
  PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  return 0;
}

// Full VI Newton steps from x0 inside the bounds [-1e30, 1e30]; returns the iterations and the reason.
void Solve(double x0, bool divergenceTest, PetscInt *iterations, SNESConvergedReason *reason) {
  SNES snes;
  Vec X, F, lower, upper;
  Mat J;
  ASSERT_EQ(PetscOptionsClear(NULL), 0);
  ASSERT_EQ(PetscOptionsInsertString(NULL,
                                     "-snes_type vinewtonrsls -snes_linesearch_type basic -ksp_type preonly "
                                     "-pc_type lu -snes_divergence_tolerance 10 -snes_max_it 50"),
            0);
  ASSERT_EQ(VecCreateSeq(PETSC_COMM_SELF, 1, &X), 0);
  ASSERT_EQ(VecDuplicate(X, &F), 0);
  ASSERT_EQ(VecDuplicate(X, &lower), 0);
  ASSERT_EQ(VecDuplicate(X, &upper), 0);
  ASSERT_EQ(VecSet(lower, -1e30), 0);
  ASSERT_EQ(VecSet(upper, 1e30), 0);
  ASSERT_EQ(MatCreateSeqDense(PETSC_COMM_SELF, 1, 1, NULL, &J), 0);
  ASSERT_EQ(SNESCreate(PETSC_COMM_SELF, &snes), 0);
  ASSERT_EQ(SNESSetFunction(snes, F, CubeRoot, NULL), 0);
  ASSERT_EQ(SNESSetJacobian(snes, J, J, CubeRootSlope, NULL), 0);
  ASSERT_EQ(SNESSetFromOptions(snes), 0);
  ASSERT_EQ(SNESVISetVariableBounds(snes, lower, upper), 0);
  if (divergenceTest) {
    ASSERT_EQ(AddDivergenceTest(snes), 0);
  }
  ASSERT_EQ(VecSet(X, x0), 0);
  ASSERT_EQ(SNESSolve(snes, NULL, X), 0);
  ASSERT_EQ(SNESGetIterationNumber(snes, iterations), 0);
  ASSERT_EQ(SNESGetConvergedReason(snes, reason), 0);
  SNESDestroy(&snes);
  MatDestroy(&J);
  VecDestroy(&upper);
  VecDestroy(&lower);
  VecDestroy(&F);
  VecDestroy(&X);
  PetscOptionsClear(NULL);
}

} // namespace

TEST(DivergenceTest, StopsTheViNewtonOnceTheResidualPassesTheTolerance) {
  PetscInt iterations;
  SNESConvergedReason reason;
  Solve(2, false, &iterations, &reason);
  EXPECT_EQ(reason, SNES_DIVERGED_MAX_IT) << "the VI Newton's own test should not see the divergence";
  EXPECT_EQ(iterations, 50);
  Solve(2, true, &iterations, &reason);
  EXPECT_EQ(reason, SNES_DIVERGED_DTOL);
  EXPECT_EQ(iterations, 10); // 2^(10/3) = 10.08 > 10 > 2^(9/3)
}
