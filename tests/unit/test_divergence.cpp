// The failure tests that the VI Newton's own convergence test leaves out (PETSc 3.18).
// - Divergence: Newton on the cube root, F(x) = cbrt(x - 1), doubles the distance to the root at each
//   full step, so |F| grows by 2^(1/3) an iteration: above 10 times the first residual after 10 iterations.
// - A stall: F(x) = 1 + x^2 has no root, and |F| >= 1 at its minimum x = 0. Newton's half steps from x = 2
//   give |F| = 5, 2.89, 1.72, 1.12, 1.22, 1.03, 2.68, ...: at the 6th iterate |F| is not half of what it was
//   5 iterations before. F(x) = exp(x) - 2 from x = 3 converges, its residual falling by more than half an
//   iteration, so the strictest window (1) leaves that solve as it is.
#include "holdfast/DivergenceTest.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <string>

using namespace holdfast;

namespace {

// A scalar residual and its slope, as SNES callbacks.
struct Scalar {
  double (*value)(double);
  double (*slope)(double);
};

PetscErrorCode Residual(SNES, Vec X, Vec F, void *ctx) {
  const PetscScalar *x;
  PetscScalar *f;
  PetscCall(VecGetArrayRead(X, &x));
  PetscCall(VecGetArray(F, &f));
  f[0] = static_cast<const Scalar *>(ctx)->value(x[0]);
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(VecRestoreArray(F, &f));
  return 0;
}

PetscErrorCode Slope(SNES, Vec X, Mat J, Mat, void *ctx) {
  const PetscScalar *x;
  PetscCall(VecGetArrayRead(X, &x));
  const PetscScalar slope = static_cast<const Scalar *>(ctx)->slope(x[0]);
  PetscCall(VecRestoreArrayRead(X, &x));
  PetscCall(MatSetValue(J, 0, 0, slope, INSERT_VALUES));
  PetscCall(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  return 0;
}

const Scalar kCubeRoot{[](double x) { return std::cbrt(x - 1); },
                       [](double x) { return 1 / (3 * std::cbrt((x - 1) * (x - 1))); }};
const Scalar kNoRoot{[](double x) { return 1 + x * x; }, [](double x) { return 2 * x; }};
const Scalar kExponential{[](double x) { return std::exp(x) - 2; }, [](double x) { return std::exp(x); }};

// VI Newton from x0 inside the bounds [-1e30, 1e30], full steps unless options say otherwise, with the
// failure tests (a stall window `stall`) or without (stall < 0); returns the iterations and the reason.
void Solve(const Scalar &residual, double x0, PetscInt stall, const std::string &options,
           PetscInt *iterations, SNESConvergedReason *reason) {
  SNES snes;
  Vec X, F, lower, upper;
  Mat J;
  ASSERT_EQ(PetscOptionsClear(NULL), 0);
  const std::string all = "-snes_type vinewtonrsls -snes_linesearch_type basic -ksp_type preonly -pc_type lu "
                          "-snes_divergence_tolerance 10 -snes_max_it 50 " +
                          options;
  ASSERT_EQ(PetscOptionsInsertString(NULL, all.c_str()), 0);
  ASSERT_EQ(VecCreateSeq(PETSC_COMM_SELF, 1, &X), 0);
  ASSERT_EQ(VecDuplicate(X, &F), 0);
  ASSERT_EQ(VecDuplicate(X, &lower), 0);
  ASSERT_EQ(VecDuplicate(X, &upper), 0);
  ASSERT_EQ(VecSet(lower, -1e30), 0);
  ASSERT_EQ(VecSet(upper, 1e30), 0);
  ASSERT_EQ(MatCreateSeqDense(PETSC_COMM_SELF, 1, 1, NULL, &J), 0);
  ASSERT_EQ(SNESCreate(PETSC_COMM_SELF, &snes), 0);
  ASSERT_EQ(SNESSetFunction(snes, F, Residual, const_cast<Scalar *>(&residual)), 0);
  ASSERT_EQ(SNESSetJacobian(snes, J, J, Slope, const_cast<Scalar *>(&residual)), 0);
  ASSERT_EQ(SNESSetFromOptions(snes), 0);
  ASSERT_EQ(SNESVISetVariableBounds(snes, lower, upper), 0);
  if (stall >= 0) {
    ASSERT_EQ(AddDivergenceTest(snes, stall), 0);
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
  Solve(kCubeRoot, 2, -1, "", &iterations, &reason);
  EXPECT_EQ(reason, SNES_DIVERGED_MAX_IT) << "the VI Newton's own test should not see the divergence";
  EXPECT_EQ(iterations, 50);
  Solve(kCubeRoot, 2, 0, "", &iterations, &reason);
  EXPECT_EQ(reason, SNES_DIVERGED_DTOL);
  EXPECT_EQ(iterations, 10); // 2^(10/3) = 10.08 > 10 > 2^(9/3)
}

TEST(DivergenceTest, StopsAStalledSolveAndLeavesAConvergingOne) {
  const std::string half = "-snes_linesearch_damping 0.5 -snes_divergence_tolerance -1";
  PetscInt iterations, converging;
  SNESConvergedReason reason;
  Solve(kNoRoot, 2, -1, half, &iterations, &reason);
  EXPECT_EQ(reason, SNES_DIVERGED_MAX_IT) << "the VI Newton's own test should not see the stall";
  Solve(kNoRoot, 2, 5, half, &iterations, &reason);
  EXPECT_EQ(reason, SNES_DIVERGED_LOCAL_MIN);
  EXPECT_EQ(iterations, 6); // |F| = 2.68 against 0.5 x 2.89 five iterations before
  Solve(kExponential, 3, -1, "", &converging, &reason);
  EXPECT_EQ(reason, SNES_CONVERGED_FNORM_RELATIVE);
  Solve(kExponential, 3, 1, "", &iterations, &reason);
  EXPECT_EQ(reason, SNES_CONVERGED_FNORM_RELATIVE);
  EXPECT_EQ(iterations, converging);
}
