// The stabilised least-squares commutator (-pc_type slsc) in its two exact limits, with LU for SIMPLE's
// matrix P = A11 - A10 D^-1 A01:
// - A00 diagonal (the mass-dominated limit): it is SIMPLE's P^-1, whatever A11;
// - A01 and A10 square and invertible, A11 = 0: it is the Schur complement's inverse, whatever A00.
// The blocks are random, A00 diagonally dominant.
#include "holdfast/StabilisedLeastSquaresCommutator.hpp"
#include <gtest/gtest.h>
#include <random>

using namespace holdfast;

namespace {

// A dense sequential matrix with entries uniform in [-1, 1], plus shift on the diagonal.
Mat Random(PetscInt m, PetscInt n, std::mt19937 &rng, PetscReal shift, bool diagonalOnly = false) {
  std::uniform_real_distribution<PetscReal> u(-1, 1);
  Mat A;
  MatCreateSeqDense(PETSC_COMM_SELF, m, n, NULL, &A);
  for (PetscInt i = 0; i < m; ++i)
    for (PetscInt j = 0; j < n; ++j)
      if (!diagonalOnly || i == j) MatSetValue(A, i, j, u(rng) + (i == j ? shift : 0), INSERT_VALUES);
  MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY);
  return A;
}

struct Blocks {
  Mat A00, A01, A10, A11, S, P;
  ~Blocks() {
    MatDestroy(&A00), MatDestroy(&A01), MatDestroy(&A10), MatDestroy(&A11), MatDestroy(&S), MatDestroy(&P);
  }
  void assemble() {
    MatCreateSchurComplement(A00, A00, A01, A10, A11, &S);
    KSP inner;
    MatSchurComplementGetKSP(S, &inner);
    KSPSetType(inner, KSPPREONLY);
    PC pc;
    KSPGetPC(inner, &pc);
    PCSetType(pc, PCLU);
    MatCreateSchurComplementPmat(A00, A01, A10, A11, MAT_SCHUR_COMPLEMENT_AINV_DIAG, MAT_INITIAL_MATRIX, &P);
  }
};

// y = slsc(x), with LU for P.
void ApplySlsc(Blocks &b, Vec x, Vec y) {
  ASSERT_EQ(RegisterStabilisedLeastSquaresCommutator(), 0);
  ASSERT_EQ(PetscOptionsSetValue(NULL, "-slsc_test_slsc_pc_type", "lu"), 0);
  PC pc;
  PCCreate(PETSC_COMM_SELF, &pc);
  PCSetOptionsPrefix(pc, "slsc_test_");
  PCSetOperators(pc, b.S, b.P);
  PCSetType(pc, PCSLSC);
  ASSERT_EQ(PCSetFromOptions(pc), 0);
  ASSERT_EQ(PCSetUp(pc), 0);
  ASSERT_EQ(PCApply(pc, x, y), 0);
  PCDestroy(&pc);
  PetscOptionsClearValue(NULL, "-slsc_test_slsc_pc_type");
}

// y = P^-1 x by LU: SIMPLE's preconditioner.
void SolveSimple(Blocks &b, Vec x, Vec y) {
  KSP lu;
  KSPCreate(PETSC_COMM_SELF, &lu);
  KSPSetOperators(lu, b.P, b.P);
  KSPSetType(lu, KSPPREONLY);
  PC pc;
  KSPGetPC(lu, &pc);
  PCSetType(pc, PCLU);
  KSPSolve(lu, x, y);
  KSPDestroy(&lu);
}

PetscReal RelativeDifference(Vec a, Vec b) {
  Vec d;
  VecDuplicate(a, &d);
  VecWAXPY(d, -1.0, b, a);
  PetscReal nd, nb;
  VecNorm(d, NORM_2, &nd);
  VecNorm(b, NORM_2, &nb);
  VecDestroy(&d);
  return nd / nb;
}

TEST(StabilisedLeastSquaresCommutator, IsSimpleWhereTheVelocityBlockIsDiagonal) {
  std::mt19937 rng(3);
  const PetscInt nu = 12, np = 5;
  Blocks b;
  b.A00 = Random(nu, nu, rng, 4, true);
  b.A01 = Random(nu, np, rng, 0);
  b.A10 = Random(np, nu, rng, 0);
  b.A11 = Random(np, np, rng, -3);
  b.assemble();
  Vec x, y, z;
  MatCreateVecs(b.P, &x, &y);
  VecDuplicate(x, &z);
  VecSetRandom(x, NULL);
  ApplySlsc(b, x, y);
  SolveSimple(b, x, z);
  EXPECT_LT(RelativeDifference(y, z), 1e-12);
  VecDestroy(&x), VecDestroy(&y), VecDestroy(&z);
}

TEST(StabilisedLeastSquaresCommutator, InvertsTheSchurComplementOfSquareCouplings) {
  std::mt19937 rng(5);
  const PetscInt n = 6;
  Blocks b;
  b.A00 = Random(n, n, rng, 8);
  b.A01 = Random(n, n, rng, 3);
  b.A10 = Random(n, n, rng, 3);
  b.A11 = NULL;
  b.assemble();
  Vec x, y, Sy;
  MatCreateVecs(b.P, &x, &y);
  VecDuplicate(x, &Sy);
  VecSetRandom(x, NULL);
  ApplySlsc(b, x, y);
  MatMult(b.S, y, Sy);
  EXPECT_LT(RelativeDifference(Sy, x), 1e-12);
  // Not SIMPLE's: A00 is not diagonal, so P^-1 x misses the Schur complement's inverse.
  SolveSimple(b, x, y);
  MatMult(b.S, y, Sy);
  EXPECT_GT(RelativeDifference(Sy, x), 1e-2);
  VecDestroy(&x), VecDestroy(&y), VecDestroy(&Sy);
}

} // namespace
