#include "holdfast/SimpleSolver.hpp"
#include "holdfast/FieldSets.hpp"
#include <algorithm>
#include <string>

namespace holdfast {

namespace {
// A sub-solve with its own options prefix; defaults tuned for SIMPLE (inexact inner solves).
PetscErrorCode CreateSubSolver(MPI_Comm comm, const std::string &prefix, PCType pc, PetscReal rtol,
                               KSP *ksp) {
  PetscCall(KSPCreate(comm, ksp));
  PetscCall(KSPSetOptionsPrefix(*ksp, prefix.c_str()));
  PetscCall(KSPSetType(*ksp, KSPGMRES));
  PetscCall(KSPSetTolerances(*ksp, rtol, 1e-50, PETSC_DEFAULT, 200));
  PC p;
  PetscCall(KSPGetPC(*ksp, &p));
  PetscCall(PCSetType(p, pc));
  PetscCall(KSPSetFromOptions(*ksp));
  return 0;
}

// x_is += a * d
PetscErrorCode AddToPart(Vec X, IS is, PetscReal a, Vec d) {
  Vec x;
  PetscCall(VecGetSubVector(X, is, &x));
  PetscCall(VecAXPY(x, a, d));
  PetscCall(VecRestoreSubVector(X, is, &x));
  return 0;
}

// b = -F_is
PetscErrorCode NegatedPart(Vec F, IS is, Vec b) {
  Vec f;
  PetscCall(VecGetSubVector(F, is, &f));
  PetscCall(VecAXPBY(b, -1.0, 0.0, f));
  PetscCall(VecRestoreSubVector(F, is, &f));
  return 0;
}
} // namespace

SimpleSolver::~SimpleSolver() {
  ISDestroy(&isU_);
  ISDestroy(&isP_);
  for (IS &is : isC_) ISDestroy(&is);
  for (Mat *m : {&A_, &Bt_, &B_, &C_, &BDB_, &S_}) MatDestroy(m);
  for (Mat &m : Jc_) MatDestroy(&m);
  for (Vec *v : {&Dinv_, &du_, &bu_, &dp_, &rp_}) VecDestroy(v);
  for (Vec &v : dc_) VecDestroy(&v);
  for (Vec &v : bc_) VecDestroy(&v);
  KSPDestroy(&kspU_);
  KSPDestroy(&kspP_);
  for (KSP &k : kspC_) KSPDestroy(&k);
}

PetscErrorCode SimpleSolver::readOptions(MPI_Comm comm) {
  PetscOptionsBegin(comm, NULL, "SIMPLE driver (-holdfast_driver simple)", NULL);
  PetscCall(PetscOptionsReal("-simple_relax_velocity",
                             "Implicit under-relaxation of the momentum predictor [-]", NULL, relaxU_,
                             &relaxU_, NULL));
  PetscCall(PetscOptionsReal("-simple_relax_pressure", "Under-relaxation of the pressure correction [-]",
                             NULL, relaxP_, &relaxP_, NULL));
  PetscCall(PetscOptionsReal("-simple_relax_fraction",
                             "Implicit under-relaxation of the transported fields (water fraction) [-]", NULL,
                             relaxC_, &relaxC_, NULL));
  PetscCall(PetscOptionsInt("-simple_correctors",
                            "Pressure correctors per outer iteration (1: SIMPLE, >1: PISO-style) [-]", NULL,
                            correctors_, &correctors_, NULL));
  PetscCall(PetscOptionsInt("-simple_max_it",
                            "Outer iterations per time step before the step is rejected (the outer tolerance "
                            "is -snes_rtol / -snes_atol on the full residual) [-]",
                            NULL, maxIt_, &maxIt_, NULL));
  PetscOptionsEnd();
  for (PetscReal a : {relaxU_, relaxP_, relaxC_})
    PetscCheck(a > 0 && a <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
               "SIMPLE relaxation factors must lie in (0, 1], got %g", (double)a);
  PetscCheck(correctors_ >= 1 && maxIt_ >= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-simple_correctors and -simple_max_it must be at least 1");
  return 0;
}

PetscErrorCode SimpleSolver::attach(SNES snes) {
  PetscCheck(layout_.find(FieldRole::Velocity) >= 0 && layout_.find(FieldRole::Pressure) >= 0,
             PetscObjectComm((PetscObject)snes), PETSC_ERR_ARG_WRONG,
             "-holdfast_driver simple needs a velocity and a pressure field");
  PetscCheck(layout_.globals == 0, PetscObjectComm((PetscObject)snes), PETSC_ERR_SUP,
             "-holdfast_driver simple solves no global unknowns (such as -flow_pressure_level mean)");
  PetscCall(SNESSetType(snes, SNESSHELL));
  PetscCall(SNESShellSetContext(snes, this));
  PetscCall(SNESShellSetSolve(snes, Solve));
  return 0;
}

PetscErrorCode SimpleSolver::setUp(SNES snes) {
  DM dm;
  PetscCall(SNESGetDM(snes, &dm));
  MPI_Comm comm = PetscObjectComm((PetscObject)snes);
  PetscInt nf;
  char **names;
  IS *fields;
  PetscCall(DMCreateFieldIS(dm, &nf, &names, &fields));
  for (PetscInt f = 0; f < nf; ++f) {
    const std::string name = names[f];
    if ((int)f == layout_.find(FieldRole::Velocity))
      isU_ = fields[f];
    else if ((int)f == layout_.find(FieldRole::Pressure))
      isP_ = fields[f];
    else {
      isC_.push_back(fields[f]);
      fieldC_.push_back((int)f);
      kspC_.push_back(nullptr);
      // Transport is convection-dominated: block Jacobi/ILU rather than AMG.
      PetscCall(CreateSubSolver(comm, "simple_" + name + "_", PCBJACOBI, 1e-3, &kspC_.back()));
    }
    PetscCall(PetscFree(names[f]));
  }
  PetscCall(PetscFree(names));
  PetscCall(PetscFree(fields));
  Jc_.assign(isC_.size(), nullptr);
  dc_.assign(isC_.size(), nullptr);
  bc_.assign(isC_.size(), nullptr);
  PetscCall(CreateSubSolver(comm, "simple_momentum_", PCHYPRE, 1e-2, &kspU_));
  PetscCall(CreateSubSolver(comm, "simple_pressure_", PCHYPRE, 1e-3, &kspP_));
  ready_ = true;
  return 0;
}

PetscErrorCode SimpleSolver::extractBlocks(Mat J) {
  const MatReuse reuse = A_ ? MAT_REUSE_MATRIX : MAT_INITIAL_MATRIX;
  PetscCall(MatCreateSubMatrix(J, isU_, isU_, reuse, &A_));
  PetscCall(MatCreateSubMatrix(J, isU_, isP_, reuse, &Bt_));
  PetscCall(MatCreateSubMatrix(J, isP_, isU_, reuse, &B_));
  PetscCall(MatCreateSubMatrix(J, isP_, isP_, reuse, &C_));
  for (size_t i = 0; i < isC_.size(); ++i) PetscCall(MatCreateSubMatrix(J, isC_[i], isC_[i], reuse, &Jc_[i]));
  if (!Dinv_) {
    PetscCall(MatCreateVecs(A_, &du_, &bu_));
    PetscCall(VecDuplicate(du_, &Dinv_));
    PetscCall(MatCreateVecs(C_, &dp_, &rp_));
    for (size_t i = 0; i < isC_.size(); ++i) PetscCall(MatCreateVecs(Jc_[i], &dc_[i], &bc_[i]));
  }
  // Patankar's implicit relaxation: the diagonal divided by a_u. D is the relaxed diagonal.
  PetscCall(MatGetDiagonal(A_, Dinv_));
  PetscCall(VecScale(Dinv_, 1.0 / relaxU_));
  PetscCall(MatDiagonalSet(A_, Dinv_, INSERT_VALUES));
  PetscCall(VecReciprocal(Dinv_));
  PetscCall(MatDiagonalScale(Bt_, Dinv_, NULL));
  // The pressure-correction operator S = C - B D^-1 B^T, consistent with the Rhie-Chow continuity rows.
  PetscCall(MatMatMult(B_, Bt_, reuse, PETSC_DEFAULT, &BDB_));
  if (!S_) {
    PetscCall(MatDuplicate(BDB_, MAT_COPY_VALUES, &S_));
    PetscCall(MatScale(S_, -1.0));
    PetscCall(MatAXPY(S_, 1.0, C_, DIFFERENT_NONZERO_PATTERN));
  } else {
    PetscCall(MatZeroEntries(S_));
    PetscCall(MatAXPY(S_, -1.0, BDB_, SUBSET_NONZERO_PATTERN));
    PetscCall(MatAXPY(S_, 1.0, C_, SUBSET_NONZERO_PATTERN));
  }
  if (relaxC_ < 1)
    for (size_t i = 0; i < isC_.size(); ++i) {
      PetscCall(MatGetDiagonal(Jc_[i], dc_[i]));
      PetscCall(VecScale(dc_[i], 1.0 / relaxC_));
      PetscCall(MatDiagonalSet(Jc_[i], dc_[i], INSERT_VALUES));
    }
  return 0;
}

PetscErrorCode SimpleSolver::subSolve(KSP ksp, Mat A, Vec b, Vec x, PetscBool *ok) {
  PetscCall(KSPSetOperators(ksp, A, A));
  PetscCall(VecZeroEntries(x));
  PetscCall(KSPSolve(ksp, b, x));
  PetscInt its;
  KSPConvergedReason reason;
  PetscCall(KSPGetIterationNumber(ksp, &its));
  PetscCall(KSPGetConvergedReason(ksp, &reason));
  krylov_ += its;
  // Inner solves are inexact by design: running out of iterations is no failure, a breakdown is.
  *ok = reason >= 0 || reason == KSP_DIVERGED_ITS ? PETSC_TRUE : PETSC_FALSE;
  return 0;
}

// Given the velocity predictor du (from the momentum equation or, in later correctors, explicit),
// solves for the pressure correction and updates u and p.
PetscErrorCode SimpleSolver::pressureStep(Vec X, Vec F, PetscBool *ok) {
  Vec Fp;
  PetscCall(MatMult(B_, du_, rp_));
  PetscCall(VecGetSubVector(F, isP_, &Fp));
  PetscCall(VecAXPY(rp_, 1.0, Fp));
  PetscCall(VecRestoreSubVector(F, isP_, &Fp));
  PetscCall(VecScale(rp_, -1.0));
  PetscCall(subSolve(kspP_, S_, rp_, dp_, ok));
  PetscCall(MatMult(Bt_, dp_, bu_)); // D^-1 B^T dp
  PetscCall(VecAXPY(du_, -1.0, bu_));
  PetscCall(AddToPart(X, isU_, 1.0, du_));
  PetscCall(AddToPart(X, isP_, relaxP_, dp_));
  return 0;
}

PetscErrorCode SimpleSolver::clip(Vec X, size_t i) {
  const FieldInfo &info = layout_.fields[fieldC_[i]];
  if (info.bounded()) PetscCall(ClipField(X, isC_[i], info.lower, info.upper));
  return 0;
}

PetscErrorCode SimpleSolver::Solve(SNES snes, Vec X) {
  SimpleSolver *s;
  PetscCall(SNESShellGetContext(snes, &s));
  if (!s->ready_) PetscCall(s->setUp(snes));
  Vec F;
  Mat J, P;
  PetscReal atol, rtol, stol, divtol, f0 = 0, fn;
  PetscInt maxit, maxf;
  PetscCall(SNESGetFunction(snes, &F, NULL, NULL));
  PetscCall(SNESGetJacobian(snes, &J, &P, NULL, NULL));
  PetscCall(SNESGetTolerances(snes, &atol, &rtol, &stol, &maxit, &maxf));
  PetscCall(SNESGetDivergenceTolerance(snes, &divtol));
  SNESConvergedReason reason = SNES_CONVERGED_ITERATING;
  PetscBool ok = PETSC_TRUE;
  for (PetscInt k = 0; reason == SNES_CONVERGED_ITERATING; ++k) {
    PetscCall(SNESComputeFunction(snes, X, F));
    PetscCall(VecNorm(F, NORM_2, &fn));
    if (k == 0) f0 = fn;
    PetscCall(SNESSetIterationNumber(snes, k));
    PetscCall(SNESMonitor(snes, k, fn));
    if (PetscIsInfOrNanReal(fn))
      reason = SNES_DIVERGED_FNORM_NAN;
    else if (fn <= atol)
      reason = SNES_CONVERGED_FNORM_ABS;
    else if (fn <= rtol * f0)
      reason = SNES_CONVERGED_FNORM_RELATIVE;
    else if (!ok)
      reason = SNES_DIVERGED_LINEAR_SOLVE;
    else if (k == s->maxIt_)
      reason = SNES_DIVERGED_MAX_IT;
    else if (divtol > 0 && fn > divtol * f0)
      reason = SNES_DIVERGED_DTOL;
    if (reason != SNES_CONVERGED_ITERATING) break;

    PetscCall(SNESComputeJacobian(snes, X, J, P));
    PetscCall(s->extractBlocks(P));
    PetscCall(NegatedPart(F, s->isU_, s->bu_)); // momentum predictor, p and fractions lagged
    PetscCall(s->subSolve(s->kspU_, s->A_, s->bu_, s->du_, &ok));
    if (!ok) continue;
    PetscCall(s->pressureStep(X, F, &ok));
    for (PetscInt i = 1; i < s->correctors_ && ok; ++i) {
      PetscCall(SNESComputeFunction(snes, X, F));
      PetscCall(NegatedPart(F, s->isU_, s->du_));
      PetscCall(VecPointwiseMult(s->du_, s->du_, s->Dinv_));
      PetscCall(s->pressureStep(X, F, &ok));
    }
    for (size_t i = 0; i < s->isC_.size() && ok; ++i) { // transport with the corrected fluxes
      PetscCall(SNESComputeFunction(snes, X, F));
      PetscCall(NegatedPart(F, s->isC_[i], s->bc_[i]));
      PetscCall(s->subSolve(s->kspC_[i], s->Jc_[i], s->bc_[i], s->dc_[i], &ok));
      PetscCall(AddToPart(X, s->isC_[i], 1.0, s->dc_[i]));
      PetscCall(s->clip(X, i));
    }
  }
  PetscCall(SNESSetConvergedReason(snes, reason));
  return 0;
}

} // namespace holdfast
