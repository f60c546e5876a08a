#include "holdfast/DivergenceTest.hpp"
// The test in place is read from the SNES itself: 3.18 has no SNESGetConvergenceTest.
#include <petsc/private/snesimpl.h>

namespace holdfast {
namespace {

struct Wrapped {
  PetscErrorCode (*test)(SNES, PetscInt, PetscReal, PetscReal, PetscReal, SNESConvergedReason *, void *);
  void *context;
  PetscErrorCode (*destroy)(void *);
  PetscReal first = 0; // the solve's first residual norm
};

PetscErrorCode Converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal ynorm, PetscReal fnorm,
                         SNESConvergedReason *reason, void *ctx) {
  auto *w = static_cast<Wrapped *>(ctx);
  PetscCall(w->test(snes, it, xnorm, ynorm, fnorm, reason, w->context));
  if (it == 0) w->first = fnorm;
  PetscReal divtol;
  PetscCall(SNESGetDivergenceTolerance(snes, &divtol));
  if (*reason == SNES_CONVERGED_ITERATING && it > 0 && divtol > 0 && fnorm > divtol * w->first) {
    PetscCall(PetscInfo(snes, "Diverged: function norm %g > %g times the first, %g\n", (double)fnorm,
                        (double)divtol, (double)w->first));
    *reason = SNES_DIVERGED_DTOL;
  }
  return 0;
}

PetscErrorCode Destroy(void *ctx) {
  auto *w = static_cast<Wrapped *>(ctx);
  if (w->destroy) PetscCall(w->destroy(w->context));
  delete w;
  return 0;
}

} // namespace

PetscErrorCode AddDivergenceTest(SNES snes) {
  PetscCheck(snes->ops->converged, PetscObjectComm((PetscObject)snes), PETSC_ERR_ORDER,
             "AddDivergenceTest: the SNES has no convergence test yet");
  if (snes->ops->converged == Converged) return 0;
  auto *w = new Wrapped{snes->ops->converged, snes->cnvP, snes->ops->convergeddestroy};
  // Handing the wrapped test's context over: SNESSetConvergenceTest would destroy it otherwise.
  snes->ops->convergeddestroy = NULL;
  PetscCall(SNESSetConvergenceTest(snes, Converged, w, Destroy));
  return 0;
}

} // namespace holdfast
