#include "holdfast/CompactSchurPreconditioner.hpp"

namespace holdfast {

PetscErrorCode AttachCompactSchurPreconditioner(SNES snes, Assembler &assembler, int pressureComponent,
                                                Mat *M) {
  KSP ksp;
  PC pc;
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscBool split;
  PetscCall(PetscObjectTypeCompare((PetscObject)pc, PCFIELDSPLIT, &split));
  if (!split || pressureComponent < 0) return 0;
  PCCompositeType type;
  PetscCall(PCFieldSplitGetType(pc, &type));
  if (type != PC_COMPOSITE_SCHUR) return 0;
  PCFieldSplitSchurPreType pre;
  Mat user;
  PetscCall(PCFieldSplitGetSchurPre(pc, &pre, &user));
  if (pre != PC_FIELDSPLIT_SCHUR_PRE_USER || user) return 0;
  if (!*M) PetscCall(assembler.createCompactBlock(pressureComponent, M));
  PetscCall(PCFieldSplitSetSchurPre(pc, PC_FIELDSPLIT_SCHUR_PRE_USER, *M));
  return 0;
}

} // namespace holdfast
