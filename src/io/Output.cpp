#include "holdfast/Output.hpp"
#include <cstdio>
#include <petscviewerhdf5.h>
#include <vector>

namespace holdfast {

PetscErrorCode WriteSnapshot(const Mesh &mesh, const Physics &physics, Assembler &assembler, Vec U,
                             double time, int index, const std::string &dir) {
  MPI_Comm comm = PetscObjectComm((PetscObject)mesh.dm);
  const Layout &L = physics.layout();
  const std::vector<std::string> derived = physics.derivedFields();
  const int dim = mesh.dim, nc = L.components, nd = (int)derived.size(), width = dim + 1 + nc + nd;
  std::vector<double> rows, values(nd);
  Vec Ul;
  PetscCall(DMGetLocalVector(mesh.dm, &Ul));
  PetscCall(DMGlobalToLocal(mesh.dm, U, INSERT_VALUES, Ul));
  const PetscScalar *u, *ul;
  PetscCall(VecGetArrayRead(U, &u));
  PetscCall(VecGetArrayRead(Ul, &ul));
  StepContext ctx;
  ctx.time = time;
  const double *Q = nullptr;
  if (nd) PetscCall(assembler.cellGradients(ul, ctx, &Q));
  const int qd = assembler.numGradientValues();
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    const PetscInt o = assembler.ownedIndex(c);
    if (o < 0) continue;
    for (int k = 0; k < dim; ++k) rows.push_back(mesh.cells[c].x[k]);
    rows.push_back(mesh.cells[c].volume);
    for (int k = 0; k < nc; ++k) rows.push_back(u[o + k]);
    if (nd)
      physics.cellDerived(mesh.cells[c], &ul[assembler.localIndex(c)], &Q[(size_t)c * qd], time,
                          values.data());
    for (int k = 0; k < nd; ++k) rows.push_back(values[k]);
  }
  PetscCall(VecRestoreArrayRead(Ul, &ul));
  PetscCall(VecRestoreArrayRead(U, &u));
  PetscCall(DMRestoreLocalVector(mesh.dm, &Ul));
  PetscMPIInt rank, size;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  int n = (int)rows.size();
  std::vector<int> counts(size), displs(size, 0);
  PetscCallMPI(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm));
  std::vector<double> all;
  if (!rank) {
    for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(displs[size - 1] + counts[size - 1]);
  }
  PetscCallMPI(
      MPI_Gatherv(rows.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, comm));
  if (!rank) {
    char path[PETSC_MAX_PATH_LEN];
    std::snprintf(path, sizeof path, "%s/cells.%04d.csv", dir.c_str(), index);
    FILE *fp = fopen(path, "w");
    PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s", path);
    fprintf(fp, "# time = %.10g s\n", time);
    const char *axes[] = {"x", "y", "z"};
    for (int k = 0; k < dim; ++k) fprintf(fp, "%s,", axes[k]);
    fprintf(fp, "volume");
    for (const FieldInfo &f : L.fields)
      for (int k = 0; k < f.components && !f.global(); ++k)
        f.components > 1 ? fprintf(fp, ",%s_%s", f.name.c_str(), axes[k])
                         : fprintf(fp, ",%s", f.name.c_str());
    for (const std::string &d : derived) fprintf(fp, ",%s", d.c_str());
    fprintf(fp, "\n");
    for (size_t i = 0; i < all.size(); i += width) {
      for (int k = 0; k < width; ++k) fprintf(fp, k ? ",%.10g" : "%.10g", all[i + k]);
      fprintf(fp, "\n");
    }
    fclose(fp);
  }
  // HDF5 for ParaView: topology, geometry and the cell fields of the state (one file per snapshot,
  // XDMF written by scripts/xdmf).
  char h5[PETSC_MAX_PATH_LEN];
  std::snprintf(h5, sizeof h5, "%s/state.%04d.h5", dir.c_str(), index);
  PetscViewer viewer;
  PetscCall(PetscViewerHDF5Open(comm, h5, FILE_MODE_WRITE, &viewer));
  PetscCall(PetscViewerPushFormat(viewer, PETSC_VIEWER_HDF5_VIZ));
  PetscCall(DMView(mesh.dm, viewer));
  // The cell fields only: the global unknowns (series.csv has them) are no field of the mesh.
  Vec cellState = U;
  IS cellDofs = nullptr;
  DM cellDM = mesh.dm;
  if (L.globals > 0) {
    std::vector<PetscInt> fields;
    for (size_t f = 0; f < L.fields.size(); ++f)
      if (!L.fields[f].global()) fields.push_back((PetscInt)f);
    PetscCall(DMCreateSubDM(mesh.dm, (PetscInt)fields.size(), fields.data(), &cellDofs, &cellDM));
    PetscCall(DMCreateGlobalVector(cellDM, &cellState));
    PetscCall(VecISCopy(U, cellDofs, SCATTER_REVERSE, cellState));
    PetscCall(PetscObjectSetName((PetscObject)cellState, "state"));
  }
  // One snapshot per file: no time dimension (TS sets the DM's output sequence to the step number).
  PetscInt seq;
  PetscReal seqTime;
  PetscCall(DMGetOutputSequenceNumber(cellDM, &seq, &seqTime));
  PetscCall(DMSetOutputSequenceNumber(cellDM, -1, 0.0));
  PetscCall(VecView(cellState, viewer));
  PetscCall(DMSetOutputSequenceNumber(cellDM, seq, seqTime));
  if (L.globals > 0) {
    PetscCall(VecDestroy(&cellState));
    PetscCall(ISDestroy(&cellDofs));
    PetscCall(DMDestroy(&cellDM));
  }
  PetscCall(PetscViewerPopFormat(viewer));
  PetscCall(PetscViewerDestroy(&viewer));
  return 0;
}

} // namespace holdfast
