#pragma once
// SNES's divergence tolerance (-snes_divergence_tolerance, ||F|| above divtol times the solve's first
// residual) for the solvers whose own convergence test leaves it out: PETSc 3.18's VI Newton tests the
// tolerances and NaN only, so a diverging solve of the sliding cargo runs until its residual overflows the
// LU (1e62 N/m after 17 iterations on L/34, where a converging solve grows by 2.7 times at most).
#include <petscsnes.h>

namespace holdfast {

// Wraps the convergence test snes has now; call after its type is set (SNESSetFromOptions).
PetscErrorCode AddDivergenceTest(SNES snes);

} // namespace holdfast
