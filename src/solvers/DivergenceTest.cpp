#include "holdfast/DivergenceTest.hpp"
// The test in place is read from the SNES itself: 3.18 has no SNESGetConvergenceTest.
#include "holdfast/StallWindow.hpp"
#include "holdfast/WrappedTest.hpp"
#include <petsc/private/snesimpl.h>

namespace holdfast {
namespace {

struct Wrapped {
  PetscErrorCode (*test)(SNES, PetscInt, PetscReal, PetscReal, PetscReal, SNESConvergedReason *, void *);
  void *context;
  PetscErrorCode (*destroy)(void *);
  StallWindow stall; // its window [iterations], 0 for none
};

PetscErrorCode Converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal ynorm, PetscReal fnorm,
                         SNESConvergedReason *reason, void *ctx) {
  auto *w = static_cast<Wrapped *>(ctx);
  PetscCall(w->test(snes, it, xnorm, ynorm, fnorm, reason, w->context));
  w->stall.record(it, fnorm);
  if (*reason != SNES_CONVERGED_ITERATING || it == 0) return 0;
  const PetscReal first = w->stall.first();
  PetscReal divtol;
  PetscCall(SNESGetDivergenceTolerance(snes, &divtol));
  if (divtol > 0 && fnorm > divtol * first) {
    PetscCall(PetscInfo(snes, "Diverged: function norm %g > %g times the first, %g\n", (double)fnorm,
                        (double)divtol, (double)first));
    *reason = SNES_DIVERGED_DTOL;
    return 0;
  }
  bool stalled;
  PetscCall(w->stall.stalled((PetscObject)snes, it, &stalled));
  if (stalled) *reason = SNES_DIVERGED_LOCAL_MIN;
  return 0;
}

} // namespace

PetscErrorCode AddDivergenceTest(SNES snes, PetscInt stallIterations) {
  PetscCheck(snes->ops->converged, PetscObjectComm((PetscObject)snes), PETSC_ERR_ORDER,
             "AddDivergenceTest: the SNES has no convergence test yet");
  PetscCheck(stallIterations >= 0, PetscObjectComm((PetscObject)snes), PETSC_ERR_ARG_OUTOFRANGE,
             "The stall test's window must not be negative, got %" PetscInt_FMT, stallIterations);
  if (snes->ops->converged == Converged) {
    static_cast<Wrapped *>(snes->cnvP)->stall.setWindow(stallIterations);
    return 0;
  }
  auto *w = new Wrapped{snes->ops->converged, snes->cnvP, snes->ops->convergeddestroy,
                        StallWindow(stallIterations)};
  // Handing the wrapped test's context over: SNESSetConvergenceTest would destroy it otherwise.
  snes->ops->convergeddestroy = NULL;
  PetscCall(SNESSetConvergenceTest(snes, Converged, w, DestroyWrapped<Wrapped>));
  return 0;
}

} // namespace holdfast
