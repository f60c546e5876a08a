#pragma once
#include "holdfast/Layout.hpp"
#include <petscsys.h>

namespace holdfast {
// The default solver (what cases/solvers/schur-compact.opts and schur-selfp.opts spell out), entered into
// the options database only where the user gave no choice of their own, so every part stays overridable.
// stepOperator: the Rhie-Chow coefficients are those of the step's own momentum diagonal (not of a fixed
// operator step, as under IDA), which the compact Schur preconditioner needs.
PetscErrorCode SetSolverDefaults(MPI_Comm comm, const Layout &layout, bool stepOperator);
} // namespace holdfast
