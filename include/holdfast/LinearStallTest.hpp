#pragma once
// A Krylov solve that has stopped converging fails at once, not at -ksp_max_it: its residual norm not
// halved over the last `window` iterations (KSP_DIVERGED_ITS). The iteration cap can then be set for the
// slow solves that still converge (large steps on fine meshes need several hundred iterations), while a
// stalled one, whose Newton step would be retried smaller anyway, stops after a window.
#include <petscksp.h>

namespace holdfast {

// Wraps the convergence test ksp has now; call after KSPSetFromOptions (SNESSetFromOptions). A window of 0
// leaves the test as it is.
PetscErrorCode AddLinearStallTest(KSP ksp, PetscInt window);

} // namespace holdfast
