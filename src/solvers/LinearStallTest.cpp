#include "holdfast/LinearStallTest.hpp"
#include "holdfast/StallWindow.hpp"
#include "holdfast/WrappedTest.hpp"

namespace holdfast {
namespace {

struct Stall {
  PetscErrorCode (*test)(KSP, PetscInt, PetscReal, KSPConvergedReason *, void *);
  void *context;
  PetscErrorCode (*destroy)(void *);
  StallWindow window;
};

PetscErrorCode Converged(KSP ksp, PetscInt it, PetscReal rnorm, KSPConvergedReason *reason, void *ctx) {
  auto *s = static_cast<Stall *>(ctx);
  PetscCall(s->test(ksp, it, rnorm, reason, s->context));
  s->window.record(it, rnorm);
  if (*reason != KSP_CONVERGED_ITERATING) return 0;
  bool stalled;
  PetscCall(s->window.stalled((PetscObject)ksp, it, &stalled));
  if (stalled) *reason = KSP_DIVERGED_ITS;
  return 0;
}

} // namespace

PetscErrorCode AddLinearStallTest(KSP ksp, PetscInt window) {
  PetscCheck(window >= 0, PetscObjectComm((PetscObject)ksp), PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_linear_stall_iterations must not be negative, got %" PetscInt_FMT, window);
  if (window == 0) return 0;
  auto *s = new Stall{nullptr, nullptr, nullptr, StallWindow(window)};
  PetscCall(KSPGetAndClearConvergenceTest(ksp, &s->test, &s->context, &s->destroy));
  PetscCall(KSPSetConvergenceTest(ksp, Converged, s, DestroyWrapped<Stall>));
  return 0;
}

} // namespace holdfast
