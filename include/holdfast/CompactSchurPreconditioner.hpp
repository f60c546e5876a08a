#pragma once
// -pc_fieldsplit_schur_precondition user, with no matrix of the user's: the pressure split's Schur
// complement is preconditioned by the pressure's compact block (CompactBlock), SIMPLE's pressure-correction
// operator, which each Jacobian refills. It replaces selfp's product A11 - A10 diag(A00)^-1 A01, which
// PETSc rebuilds, pattern and all, at every preconditioner set-up.
#include "holdfast/Assembler.hpp"
#include <petscsnes.h>

namespace holdfast {

// M: the block's matrix, made at the first call that asks for it (null until then) and shared by the
// solvers of later calls; the caller destroys it.
PetscErrorCode AttachCompactSchurPreconditioner(SNES snes, Assembler &assembler, int pressureComponent,
                                                Mat *M);

} // namespace holdfast
