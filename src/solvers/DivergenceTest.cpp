#include "holdfast/DivergenceTest.hpp"
// The test in place is read from the SNES itself: 3.18 has no SNESGetConvergenceTest.
#include <petsc/private/snesimpl.h>
#include <vector>

namespace holdfast {
namespace {

struct Wrapped {
  PetscErrorCode (*test)(SNES, PetscInt, PetscReal, PetscReal, PetscReal, SNESConvergedReason *, void *);
  void *context;
  PetscErrorCode (*destroy)(void *);
  PetscInt stall = 0;           // the stall test's window [iterations], 0 for none
  std::vector<PetscReal> norms; // the solve's residual norms so far
};

PetscErrorCode Converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal ynorm, PetscReal fnorm,
                         SNESConvergedReason *reason, void *ctx) {
  auto *w = static_cast<Wrapped *>(ctx);
  PetscCall(w->test(snes, it, xnorm, ynorm, fnorm, reason, w->context));
  if (it == 0) w->norms.clear();
  w->norms.push_back(fnorm);
  if (*reason != SNES_CONVERGED_ITERATING || it == 0) return 0;
  const PetscReal first = w->norms.front();
  PetscReal divtol;
  PetscCall(SNESGetDivergenceTolerance(snes, &divtol));
  if (divtol > 0 && fnorm > divtol * first) {
    PetscCall(PetscInfo(snes, "Diverged: function norm %g > %g times the first, %g\n", (double)fnorm,
                        (double)divtol, (double)first));
    *reason = SNES_DIVERGED_DTOL;
    return 0;
  }
  const size_t n = w->norms.size();
  if (w->stall > 0 && n > (size_t)w->stall && fnorm > 0.5 * w->norms[n - 1 - w->stall]) {
    PetscCall(PetscInfo(snes, "Stalled: function norm %g not half of %g, %" PetscInt_FMT " iterations ago\n",
                        (double)fnorm, (double)w->norms[n - 1 - w->stall], w->stall));
    *reason = SNES_DIVERGED_LOCAL_MIN;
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

PetscErrorCode AddDivergenceTest(SNES snes, PetscInt stallIterations) {
  PetscCheck(snes->ops->converged, PetscObjectComm((PetscObject)snes), PETSC_ERR_ORDER,
             "AddDivergenceTest: the SNES has no convergence test yet");
  PetscCheck(stallIterations >= 0, PetscObjectComm((PetscObject)snes), PETSC_ERR_ARG_OUTOFRANGE,
             "The stall test's window must not be negative, got %" PetscInt_FMT, stallIterations);
  if (snes->ops->converged == Converged) {
    static_cast<Wrapped *>(snes->cnvP)->stall = stallIterations;
    return 0;
  }
  auto *w = new Wrapped{snes->ops->converged, snes->cnvP, snes->ops->convergeddestroy, stallIterations, {}};
  // Handing the wrapped test's context over: SNESSetConvergenceTest would destroy it otherwise.
  snes->ops->convergeddestroy = NULL;
  PetscCall(SNESSetConvergenceTest(snes, Converged, w, Destroy));
  return 0;
}

} // namespace holdfast
