#include "holdfast/StabilisedLeastSquaresCommutator.hpp"
// The type sets its operations as PETSc's own preconditioners do, through the private header.
#include <petsc/private/pcimpl.h>
#include <string>
#include <vector>

namespace holdfast {
namespace {

// 0.7: the fewest Krylov iterations on the cavity from 128^2 on; smaller weights flatten the growth with
// the mesh further at more iterations on every mesh (docs/speed.md).
constexpr PetscReal kWallScale = 0.7;
constexpr const char *kWallScaleHelp =
    "Weight of the velocities next to a wall in the commutator's D^-1, in (0, 1] (1: unweighted) [-]";

struct Data {
  KSP simple = nullptr;             // approximately inverts P, SIMPLE's matrix
  Vec Dinv = nullptr;               // 1 / diag(A00), its wall rows weighted, on the velocity split
  Vec u1 = nullptr, u2 = nullptr;   // velocity-split work vectors
  Vec p1 = nullptr, p2 = nullptr;   // pressure work vectors
  PetscReal wallScale = kWallScale; // D^-1 of the rows that carry a wall's viscous term, scaled by it
};

PetscErrorCode DestroyVectors(Data *d) {
  PetscCall(VecDestroy(&d->Dinv));
  PetscCall(VecDestroy(&d->u1));
  PetscCall(VecDestroy(&d->u2));
  PetscCall(VecDestroy(&d->p1));
  PetscCall(VecDestroy(&d->p2));
  return 0;
}

PetscErrorCode SchurBlocks(PC pc, Mat *A00, Mat *Ap00, Mat *A01, Mat *A10, Mat *A11) {
  Mat S;
  PetscCall(PCGetOperators(pc, &S, NULL));
  PetscBool schur;
  PetscCall(PetscObjectTypeCompare((PetscObject)S, MATSCHURCOMPLEMENT, &schur));
  PetscCheck(schur, PetscObjectComm((PetscObject)pc), PETSC_ERR_ARG_WRONG,
             "-pc_type slsc preconditions a Schur complement: use it on the pressure split of "
             "-pc_fieldsplit_type schur (-fieldsplit_pressure_pc_type slsc)");
  PetscCall(MatSchurComplementGetSubMatrices(S, A00, Ap00, A01, A10, A11));
  return 0;
}

// The velocities next to a wall, damped in the commutator's weights after Elman and Tuminaro's
// boundary-adjusted least-squares commutator (ETNA 35, 2009): there the commutator of the momentum operator
// with the gradient fails, and with undamped weights that error grows with each mesh doubling. A row of A00
// sums to its mass term plus its faces' convection, which continuity makes ~ 0, except where a wall adds its
// viscous term to the diagonal alone. At the large steps the commutator is for, the mass term is small, and
// the rows next to a wall are those that sum to more than a quarter of their diagonal while coupling to
// their neighbours by more than a quarter of it too (a row of mass alone couples to none, and SIMPLE's limit
// stays exact). Where the mass term is comparable to the couplings (Courant numbers near 1) every row passes
// that test, and it no longer tells walls apart: if more than a third of the rows pass, none is weighted.
// The weighted rows' D is divided by scale (their D^-1 multiplied by it).
PetscErrorCode ScaleWallRows(Mat A, PetscReal scale, Vec diag) {
  PetscInt r0, r1;
  PetscCall(MatGetOwnershipRange(A, &r0, &r1));
  const PetscScalar *dg;
  PetscCall(VecGetArrayRead(diag, &dg));
  std::vector<PetscInt> walls;
  for (PetscInt r = r0; r < r1; ++r) {
    PetscInt n;
    const PetscInt *cols;
    const PetscScalar *vals;
    PetscReal sum = 0, coupling = 0;
    PetscCall(MatGetRow(A, r, &n, &cols, &vals));
    for (PetscInt k = 0; k < n; ++k) {
      sum += PetscRealPart(vals[k]);
      if (cols[k] != r) coupling += PetscAbsScalar(vals[k]);
    }
    PetscCall(MatRestoreRow(A, r, &n, &cols, &vals));
    const PetscReal d = PetscAbsScalar(dg[r - r0]);
    if (PetscAbsReal(sum) > 0.25 * d && coupling > 0.25 * d) walls.push_back(r - r0);
  }
  PetscCall(VecRestoreArrayRead(diag, &dg));
  PetscInt counts[2] = {(PetscInt)walls.size(), r1 - r0};
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, counts, 2, MPIU_INT, MPI_SUM, PetscObjectComm((PetscObject)A)));
  if (3 * counts[0] > counts[1]) {
    PetscCall(
        PetscInfo(A, "slsc: %" PetscInt_FMT " of %" PetscInt_FMT " rows look like a wall's; none weighted\n",
                  counts[0], counts[1]));
    return 0;
  }
  PetscScalar *w;
  PetscCall(VecGetArray(diag, &w));
  for (PetscInt i : walls) w[i] /= scale;
  PetscCall(VecRestoreArray(diag, &w));
  return 0;
}

PetscErrorCode SetUp(PC pc) {
  Data *d = (Data *)pc->data;
  Mat Ap00, P;
  PetscCall(SchurBlocks(pc, NULL, &Ap00, NULL, NULL, NULL));
  PetscCall(PCGetOperators(pc, NULL, &P));
  // The work vectors follow the splits' sizes, should a new field decomposition change them.
  PetscInt nu = -1, np = -1, mu, mp;
  if (d->Dinv) PetscCall(VecGetLocalSize(d->Dinv, &nu));
  if (d->p1) PetscCall(VecGetLocalSize(d->p1, &np));
  PetscCall(MatGetLocalSize(Ap00, &mu, NULL));
  PetscCall(MatGetLocalSize(P, &mp, NULL));
  if (nu != mu || np != mp) {
    PetscCall(DestroyVectors(d));
    PetscCall(MatCreateVecs(Ap00, &d->u1, &d->Dinv));
    PetscCall(VecDuplicate(d->u1, &d->u2));
    PetscCall(MatCreateVecs(P, &d->p1, &d->p2));
  }
  PetscCall(MatGetDiagonal(Ap00, d->Dinv));
  if (d->wallScale != 1) PetscCall(ScaleWallRows(Ap00, d->wallScale, d->Dinv));
  PetscCall(VecReciprocal(d->Dinv));
  PetscCall(KSPSetOperators(d->simple, P, P));
  return 0;
}

PetscErrorCode Apply(PC pc, Vec x, Vec y) {
  Data *d = (Data *)pc->data;
  Mat A00, A01, A10, A11;
  PetscCall(SchurBlocks(pc, &A00, NULL, &A01, &A10, &A11));
  PetscCall(KSPSolve(d->simple, x, d->p1));
  PetscCall(KSPCheckSolve(d->simple, pc, d->p1));
  PetscCall(MatMult(A01, d->p1, d->u1));
  PetscCall(VecPointwiseMult(d->u1, d->u1, d->Dinv));
  PetscCall(MatMult(A00, d->u1, d->u2));
  PetscCall(VecPointwiseMult(d->u2, d->u2, d->Dinv));
  PetscCall(MatMult(A10, d->u2, d->p2));
  if (A11) {
    PetscCall(MatMult(A11, d->p1, y));
    PetscCall(VecAXPY(d->p2, -1.0, y));
  }
  PetscCall(KSPSolve(d->simple, d->p2, y));
  PetscCall(KSPCheckSolve(d->simple, pc, y));
  PetscCall(VecScale(y, -1.0));
  return 0;
}

PetscErrorCode CheckWallScale(MPI_Comm comm, PetscReal w) {
  PetscCheck(w > 0 && w <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-pc_slsc_wall_scale must lie in (0, 1], got %g", (double)w);
  return 0;
}

PetscErrorCode SetFromOptions(PC pc, PetscOptionItems *PetscOptionsObject) {
  Data *d = (Data *)pc->data;
  const char *prefix;
  PetscCall(PCGetOptionsPrefix(pc, &prefix));
  PetscCall(KSPSetOptionsPrefix(d->simple, prefix));
  PetscCall(KSPAppendOptionsPrefix(d->simple, "slsc_"));
  PetscCall(KSPSetFromOptions(d->simple));
  PetscOptionsHeadBegin(PetscOptionsObject, "Stabilised least-squares commutator (-pc_type slsc)");
  PetscCall(PetscOptionsReal("-pc_slsc_wall_scale", kWallScaleHelp, NULL, d->wallScale, &d->wallScale, NULL));
  PetscOptionsHeadEnd();
  PetscCall(CheckWallScale(PetscObjectComm((PetscObject)pc), d->wallScale));
  return 0;
}

PetscErrorCode View(PC pc, PetscViewer viewer) {
  Data *d = (Data *)pc->data;
  PetscBool ascii;
  PetscCall(PetscObjectTypeCompare((PetscObject)viewer, PETSCVIEWERASCII, &ascii));
  if (!ascii) return 0;
  PetscCall(
      PetscViewerASCIIPrintf(viewer,
                             "  -P^-1 (A10 W A00 W A01 - A11) P^-1, W = diag(A00)^-1 (times %g next to a "
                             "wall), P = A11 - A10 diag(A00)^-1 A01; P's solver:\n",
                             (double)d->wallScale));
  PetscCall(PetscViewerASCIIPushTab(viewer));
  PetscCall(KSPView(d->simple, viewer));
  PetscCall(PetscViewerASCIIPopTab(viewer));
  return 0;
}

PetscErrorCode Reset(PC pc) {
  Data *d = (Data *)pc->data;
  PetscCall(DestroyVectors(d));
  PetscCall(KSPReset(d->simple));
  return 0;
}

PetscErrorCode Destroy(PC pc) {
  Data *d = (Data *)pc->data;
  PetscCall(DestroyVectors(d));
  PetscCall(KSPDestroy(&d->simple));
  delete d;
  pc->data = nullptr;
  return 0;
}

PetscErrorCode Create(PC pc) {
  Data *d = new Data;
  pc->data = d;
  PetscCall(KSPCreate(PetscObjectComm((PetscObject)pc), &d->simple));
  PetscCall(PetscObjectIncrementTabLevel((PetscObject)d->simple, (PetscObject)pc, 1));
  PetscCall(KSPSetType(d->simple, KSPPREONLY));
  PC inner;
  PetscCall(KSPGetPC(d->simple, &inner));
  PetscCall(PCSetType(inner, PCHYPRE));
  pc->ops->setup = SetUp;
  pc->ops->apply = Apply;
  pc->ops->setfromoptions = SetFromOptions;
  pc->ops->view = View;
  pc->ops->reset = Reset;
  pc->ops->destroy = Destroy;
  return 0;
}

} // namespace

PetscErrorCode CheckStabilisedLeastSquaresCommutatorOptions(MPI_Comm comm, const char *prefix) {
  char type[64] = "";
  PetscBool set;
  PetscCall(PetscOptionsGetString(NULL, prefix, "-pc_type", type, sizeof type, &set));
  // Elsewhere the option is left unread, so that PETSc reports it as unused.
  if (!set || std::string(type) != PCSLSC) return 0;
  PetscReal w = kWallScale;
  PetscOptionsBegin(comm, prefix,
                    "Stabilised least-squares commutator (-pc_type slsc), checked before the run", NULL);
  PetscCall(PetscOptionsReal("-pc_slsc_wall_scale", kWallScaleHelp, NULL, w, &w, NULL));
  PetscOptionsEnd();
  PetscCall(CheckWallScale(comm, w));
  return 0;
}

PetscErrorCode RegisterStabilisedLeastSquaresCommutator() {
  static bool registered = false;
  if (!registered) PetscCall(PCRegister(PCSLSC, Create));
  registered = true;
  return 0;
}

} // namespace holdfast
