#pragma once
// The thesis' segregated SIMPLE algorithm (ch. 2 Fig. 2.3), as a nonlinear solver of the very
// system the monolithic Newton solves: the same residual, the same time scheme (TS hands both the
// same shifted IFunction), the same boundary conditions and output.
//
// One outer iteration, in delta form on the blocks of the assembled Jacobian J(U):
//   momentum predictor  (A + (1/a_u - 1) diag A) du* = -F_u           pressure and fractions lagged
//   pressure correction (C - B D^-1 B^T) dp = -(F_p + B du*)         D = diag of the relaxed A
//   velocity correction du = du* - D^-1 B^T dp;  u += du;  p += a_p dp
//   [PISO: further correctors with du* = -D^-1 F_u at the corrected state]
//   each transported field f: (J_ff + (1/a_c - 1) diag J_ff) dc = -F_f(U), the residual at the new
//   velocity and fluxes, J_ff from the start of the outer iteration; c += dc, clipped to [0, 1]
// until |F(U)| meets the SNES tolerances. The face fluxes are always the Rhie-Chow fluxes of the
// current (u, p), so the corrected fluxes are the consistent ones. A, B, B^T, C and J_ff are the
// AD derivatives of the same term code the Newton solver uses: no kernel exists twice.
#include "holdfast/Layout.hpp"
#include <petscdm.h>
#include <petscsnes.h>
#include <vector>

namespace holdfast {

class SimpleSolver {
public:
  explicit SimpleSolver(const Layout &layout) : layout_(layout) {}
  ~SimpleSolver();
  PetscErrorCode readOptions(MPI_Comm comm);
  // Turns snes (whose function and Jacobian the TS has set) into a SIMPLE solver.
  PetscErrorCode attach(SNES snes);
  PetscInt krylovIterations() const { return krylov_; } // all sub-solves, since the start

private:
  static PetscErrorCode Solve(SNES snes, Vec X);
  PetscErrorCode setUp(SNES snes);
  PetscErrorCode extractBlocks(Mat J);
  PetscErrorCode pressureStep(Vec X, Vec F, PetscBool *ok);
  PetscErrorCode subSolve(KSP ksp, Mat A, Vec b, Vec x, PetscBool *ok);
  PetscErrorCode clip(Vec X, size_t i); // transported field i into its bounds

  const Layout &layout_;
  PetscReal relaxU_ = 1.0, relaxP_ = 1.0, relaxC_ = 1.0; // tuned: see the SIMPLE section of README
  PetscInt correctors_ = 3, maxIt_ = 200;
  PetscInt krylov_ = 0;
  bool ready_ = false;
  IS isU_ = nullptr, isP_ = nullptr;
  std::vector<IS> isC_;     // the transported fields, solved in layout order
  std::vector<int> fieldC_; // their layout fields
  Mat A_ = nullptr, Bt_ = nullptr, B_ = nullptr, C_ = nullptr; // Bt_ is scaled by D^-1
  Mat BDB_ = nullptr, S_ = nullptr;                            // B D^-1 B^T and C - B D^-1 B^T
  std::vector<Mat> Jc_;
  Vec Dinv_ = nullptr, du_ = nullptr, bu_ = nullptr, dp_ = nullptr, rp_ = nullptr;
  std::vector<Vec> dc_, bc_;
  KSP kspU_ = nullptr, kspP_ = nullptr;
  std::vector<KSP> kspC_;
};

} // namespace holdfast
