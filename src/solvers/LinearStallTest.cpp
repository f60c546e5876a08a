#include "holdfast/LinearStallTest.hpp"
#include <vector>

namespace holdfast {
namespace {

struct Stall {
  PetscErrorCode (*test)(KSP, PetscInt, PetscReal, KSPConvergedReason *, void *);
  void *context;
  PetscErrorCode (*destroy)(void *);
  PetscInt window;
  std::vector<PetscReal> norms; // this solve's residual norm at each iteration so far
};

PetscErrorCode Converged(KSP ksp, PetscInt it, PetscReal rnorm, KSPConvergedReason *reason, void *ctx) {
  auto *s = static_cast<Stall *>(ctx);
  PetscCall(s->test(ksp, it, rnorm, reason, s->context));
  // By iteration number: restarted GMRES tests the same iteration at the end of a cycle and the start of
  // the next.
  s->norms.resize((size_t)it + 1);
  s->norms[it] = rnorm;
  if (*reason != KSP_CONVERGED_ITERATING || it < s->window) return 0;
  const PetscReal before = s->norms[it - s->window];
  if (rnorm > 0.5 * before) {
    PetscCall(PetscInfo(ksp, "Stalled: residual norm %g not half of %g, %" PetscInt_FMT " iterations ago\n",
                        (double)rnorm, (double)before, s->window));
    *reason = KSP_DIVERGED_ITS;
  }
  return 0;
}

PetscErrorCode Destroy(void *ctx) {
  auto *s = static_cast<Stall *>(ctx);
  if (s->destroy) PetscCall(s->destroy(s->context));
  delete s;
  return 0;
}

} // namespace

PetscErrorCode AddLinearStallTest(KSP ksp, PetscInt window) {
  PetscCheck(window >= 0, PetscObjectComm((PetscObject)ksp), PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_linear_stall_iterations must not be negative, got %" PetscInt_FMT, window);
  if (window == 0) return 0;
  auto *s = new Stall{nullptr, nullptr, nullptr, window, {}};
  PetscCall(KSPGetAndClearConvergenceTest(ksp, &s->test, &s->context, &s->destroy));
  PetscCall(KSPSetConvergenceTest(ksp, Converged, s, Destroy));
  return 0;
}

} // namespace holdfast
