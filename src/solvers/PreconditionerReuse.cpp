#include "holdfast/PreconditionerReuse.hpp"
// The test in place is taken over from the KSP itself: KSPSetConvergenceTest would destroy its context.
#include <petsc/private/kspimpl.h>

namespace holdfast {

PetscErrorCode PreconditionerReuse::setUp(SNES snes, PetscInt maxIterations) {
  MPI_Comm comm = PetscObjectComm((PetscObject)snes);
  PetscCheck(maxIterations >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_pc_reuse_its must not be negative, got %" PetscInt_FMT, maxIterations);
  maxIterations_ = maxIterations;
  if (!active()) return 0;
  PetscBool reduced;
  PetscCall(PetscObjectTypeCompare((PetscObject)snes, SNESVINEWTONRSLS, &reduced));
  PetscCheck(!reduced, comm, PETSC_ERR_ARG_INCOMP,
             "-holdfast_pc_reuse_its: the reduced-space VI Newton (-snes_type vinewtonrsls) builds a new "
             "reduced matrix at every iterate, so there is no preconditioner to keep; use -snes_type "
             "vinewtonssls, or -holdfast_pc_reuse_its 0");
  KSP ksp;
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscBool preonly;
  PetscCall(PetscObjectTypeCompare((PetscObject)ksp, KSPPREONLY, &preonly));
  PetscCheck(
      !preonly, comm, PETSC_ERR_ARG_INCOMP,
      "-holdfast_pc_reuse_its needs a Krylov method (-ksp_type gmres or fgmres): with -ksp_type preonly "
      "the old preconditioner's direction would be taken unchecked");
  PetscCheck(ksp->converged != Converged, comm, PETSC_ERR_ORDER, "PreconditionerReuse: set up twice");
  test_ = ksp->converged;
  testContext_ = ksp->cnvP;
  testDestroy_ = ksp->convergeddestroy;
  ksp->convergeddestroy = NULL; // handed over to Destroy
  PetscCall(KSPSetConvergenceTest(ksp, Converged, this, Destroy));
  return 0;
}

PetscErrorCode PreconditionerReuse::beforeJacobian(SNES snes, PetscInt iteration) {
  if (iteration == 0) {
    if (retry_) rebuild_ = true; // the last solve's step was rejected: its factors may be why
    retry_ = true;
  }
  if (rebuild_) {
    PetscCall(SNESSetLagPreconditioner(snes, -2)); // this Jacobian's, then kept (-1)
    rebuild_ = false;
    stale_ = false;
    ++builds_;
  } else {
    PetscCall(SNESSetLagPreconditioner(snes, -1));
    stale_ = true;
  }
  return 0;
}

PetscErrorCode PreconditionerReuse::Converged(KSP ksp, PetscInt it, PetscReal rnorm,
                                              KSPConvergedReason *reason, void *ctx) {
  auto *self = static_cast<PreconditionerReuse *>(ctx);
  PetscCall(self->test_(ksp, it, rnorm, reason, self->testContext_));
  if (!self->stale_) return 0;
  if (*reason == KSP_CONVERGED_ITERATING && it >= self->maxIterations_) {
    PetscCall(
        PetscInfo(ksp, "The kept preconditioner needed %" PetscInt_FMT " iterations: rebuilt next\n", it));
    *reason = KSP_CONVERGED_ITS;
    self->rebuild_ = true;
  } else if (*reason < 0) {
    self->rebuild_ = true;
  }
  return 0;
}

PetscErrorCode PreconditionerReuse::Destroy(void *ctx) {
  auto *self = static_cast<PreconditionerReuse *>(ctx);
  if (self->testDestroy_) PetscCall(self->testDestroy_(self->testContext_));
  self->testDestroy_ = nullptr;
  return 0;
}

} // namespace holdfast
