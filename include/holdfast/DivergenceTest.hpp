#pragma once
// The failure tests that PETSc 3.18's VI Newton leaves out of its convergence test, which looks at the
// tolerances and NaN only:
// - SNES's divergence tolerance (-snes_divergence_tolerance, ||F|| above divtol times the solve's first
//   residual): without it a diverging solve of the sliding cargo runs until its residual overflows the LU
//   (1e62 N/m after 17 iterations on L/34, where a converging solve grows by 2.7 times at most);
// - a stall: ||F|| not halved over the last `stallIterations` iterations (SNES_DIVERGED_LOCAL_MIN). Newton
//   can sit at a residual its directions do not reduce, each line search ending near lambda = 0, until
//   -snes_max_it; a failed solve is retried with a smaller step at once.
#include <petscsnes.h>

namespace holdfast {

// Wraps the convergence test snes has now; call after its type is set (SNESSetFromOptions). A
// stallIterations of 0 leaves the stall test out.
PetscErrorCode AddDivergenceTest(SNES snes, PetscInt stallIterations = 0);

} // namespace holdfast
