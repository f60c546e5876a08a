#pragma once
#include "holdfast/Layout.hpp"
#include <petscsys.h>

namespace holdfast {
// The default solver (what cases/solvers/schur-selfp.opts spells out), entered into the options
// database only where the user gave no choice of their own, so every part stays overridable.
PetscErrorCode SetSolverDefaults(const Layout &layout);
} // namespace holdfast
