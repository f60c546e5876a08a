// The stabilised least-squares commutator (-pc_type slsc) in its two exact limits, with LU for SIMPLE's
// matrix P = A11 - A10 D^-1 A01:
// - A00 diagonal (the mass-dominated limit): it is SIMPLE's P^-1, whatever A11 and the wall weights;
// - A01 and A10 square and invertible, A11 = 0: it is the Schur complement's inverse, whatever A00;
// and its weights of the velocities next to a wall (-pc_slsc_wall_scale) on a 1D viscous row of cells.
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

// y = slsc(x), with LU for P, the velocities next to a wall weighted by wallScale (1: unweighted, as the
// exact limits need; the type's default is 0.7).
void ApplySlsc(Blocks &b, Vec x, Vec y, const char *wallScale = "1") {
  ASSERT_EQ(RegisterStabilisedLeastSquaresCommutator(), 0);
  ASSERT_EQ(PetscOptionsSetValue(NULL, "-slsc_test_slsc_pc_type", "lu"), 0);
  ASSERT_EQ(PetscOptionsSetValue(NULL, "-slsc_test_pc_slsc_wall_scale", wallScale), 0);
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
  PetscOptionsClearValue(NULL, "-slsc_test_pc_slsc_wall_scale");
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
  SolveSimple(b, x, z);
  ApplySlsc(b, x, y);
  EXPECT_LT(RelativeDifference(y, z), 1e-12);
  // A row of mass alone is no wall's: the weights leave this limit exact.
  ApplySlsc(b, x, y, "0.5");
  EXPECT_LT(RelativeDifference(y, z), 1e-12);
  VecDestroy(&x), VecDestroy(&y), VecDestroy(&z);
}

// A00 of one velocity component on a 1D row of nu cells with walls at both ends: each cell's mass term, face
// coefficients 1, the wall's face at half a cell (2); the couplings to 4 pressures random.
void RowOfCells(Blocks &b, PetscInt nu, PetscReal mass) {
  std::mt19937 rng(7);
  const PetscInt np = 4;
  MatCreateSeqDense(PETSC_COMM_SELF, nu, nu, NULL, &b.A00);
  for (PetscInt i = 0; i < nu; ++i) {
    const bool wall = i == 0 || i == nu - 1;
    MatSetValue(b.A00, i, i, mass + (wall ? 3 : 2), INSERT_VALUES);
    if (i > 0) MatSetValue(b.A00, i, i - 1, -1, INSERT_VALUES);
    if (i < nu - 1) MatSetValue(b.A00, i, i + 1, -1, INSERT_VALUES);
  }
  MatAssemblyBegin(b.A00, MAT_FINAL_ASSEMBLY);
  MatAssemblyEnd(b.A00, MAT_FINAL_ASSEMBLY);
  b.A01 = Random(nu, np, rng, 0);
  b.A10 = Random(np, nu, rng, 0);
  b.A11 = Random(np, np, rng, -3);
  b.assemble();
}

// Viscous-dominated (mass 0.01 against the couplings' 2): the end rows alone are a wall's, and their weight
// in D^-1 is multiplied by the scale.
TEST(StabilisedLeastSquaresCommutator, WeightsTheVelocitiesNextToAWall) {
  const PetscInt nu = 10;
  Blocks b;
  RowOfCells(b, nu, 0.01);
  Vec x, y, z, p1, p2, u1, u2, w;
  MatCreateVecs(b.P, &x, &y);
  for (Vec *v : {&z, &p1, &p2}) VecDuplicate(x, v);
  MatCreateVecs(b.A00, &u1, &u2);
  VecDuplicate(u1, &w);
  VecSetRandom(x, NULL);
  ApplySlsc(b, x, y, "0.5");
  // -P^-1 (A10 W A00 W A01 - A11) P^-1 x, W = D^-1 with its two end entries halved
  MatGetDiagonal(b.A00, w);
  VecReciprocal(w);
  PetscScalar half[2] = {0, 0};
  const PetscInt ends[2] = {0, nu - 1};
  VecGetValues(w, 2, ends, half);
  half[0] *= 0.5, half[1] *= 0.5;
  VecSetValues(w, 2, ends, half, INSERT_VALUES);
  VecAssemblyBegin(w), VecAssemblyEnd(w);
  SolveSimple(b, x, p1);
  MatMult(b.A01, p1, u1);
  VecPointwiseMult(u1, u1, w);
  MatMult(b.A00, u1, u2);
  VecPointwiseMult(u2, u2, w);
  MatMult(b.A10, u2, p2);
  MatMult(b.A11, p1, z);
  VecAXPY(p2, -1.0, z);
  SolveSimple(b, p2, z);
  VecScale(z, -1.0);
  EXPECT_LT(RelativeDifference(y, z), 1e-12);
  // ... where the unweighted commutator differs from it.
  ApplySlsc(b, x, y);
  EXPECT_GT(RelativeDifference(y, z), 1e-3);
  for (Vec *v : {&x, &y, &z, &p1, &p2, &u1, &u2, &w}) VecDestroy(v);
}

// The same row at a Courant number near 1 (mass 2 against the couplings' 2): every row then sums to more than
// a quarter of its diagonal, the test no longer tells the walls apart, and none is weighted.
TEST(StabilisedLeastSquaresCommutator, WeightsNoRowWhereTheMassIsComparable) {
  Blocks b;
  RowOfCells(b, 10, 2);
  Vec x, y, z;
  MatCreateVecs(b.P, &x, &y);
  VecDuplicate(x, &z);
  VecSetRandom(x, NULL);
  ApplySlsc(b, x, y, "0.5");
  ApplySlsc(b, x, z);
  EXPECT_EQ(RelativeDifference(y, z), 0);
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
