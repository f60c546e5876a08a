#pragma once
// A convergence test that wraps the one its solver had (DivergenceTest, LinearStallTest): W holds the wrapped
// test's context and destroy, which the wrapper's own destroy hands on.
#include <petscsys.h>

namespace holdfast {

template <class W> PetscErrorCode DestroyWrapped(void *ctx) {
  auto *w = static_cast<W *>(ctx);
  if (w->destroy) PetscCall(w->destroy(w->context));
  delete w;
  return 0;
}

} // namespace holdfast
