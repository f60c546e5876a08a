#include "holdfast/CompactBlock.hpp"

namespace holdfast {

PetscErrorCode CompactBlock::setUp(DM dm, int component, const std::vector<PetscInt> &ownedCells,
                                   const std::vector<PetscInt> &localIndex,
                                   const std::vector<PetscInt> &cellGlobal,
                                   const std::vector<std::vector<PetscInt>> &neighbours) {
  MPI_Comm comm = PetscObjectComm((PetscObject)dm);
  comm_ = comm;
  const size_t n = localIndex.size(), nOwned = ownedCells.size();
  component_ = component;
  ownedOrder_.assign(n, -1);
  for (size_t o = 0; o < nOwned; ++o) ownedOrder_[ownedCells[o]] = (PetscInt)o;
  // The owned cells' rows follow their global numbers from this rank's first row; the ghosts' rows come
  // from their owners, through a state vector's entries of the component.
  std::vector<PetscInt> sorted(ownedCells);
  std::sort(sorted.begin(), sorted.end(),
            [&](PetscInt a, PetscInt b) { return cellGlobal[a] < cellGlobal[b]; });
  PetscInt first = 0, mine = (PetscInt)nOwned;
  PetscCallMPI(MPI_Exscan(&mine, &first, 1, MPIU_INT, MPI_SUM, comm));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) first = 0;
  first_ = first;
  Vec g, l;
  PetscCall(DMGetGlobalVector(dm, &g));
  PetscCall(DMGetLocalVector(dm, &l));
  PetscCall(VecSet(g, -1.0));
  for (size_t k = 0; k < nOwned; ++k)
    PetscCall(
        VecSetValue(g, cellGlobal[sorted[k]] + component, (PetscScalar)(first + (PetscInt)k), INSERT_VALUES));
  PetscCall(VecAssemblyBegin(g));
  PetscCall(VecAssemblyEnd(g));
  PetscCall(DMGlobalToLocal(dm, g, INSERT_VALUES, l));
  const PetscScalar *a;
  PetscCall(VecGetArrayRead(l, &a));
  index_.resize(n);
  for (size_t c = 0; c < n; ++c) index_[c] = (PetscInt)PetscRealPart(a[localIndex[c] + component]);
  PetscCall(VecRestoreArrayRead(l, &a));
  PetscCall(DMRestoreLocalVector(dm, &l));
  PetscCall(DMRestoreGlobalVector(dm, &g));
  cells_.assign(nOwned, {});
  offset_.assign(nOwned + 1, 0);
  rows_.resize(nOwned);
  for (size_t o = 0; o < nOwned; ++o) {
    const PetscInt c = ownedCells[o];
    std::vector<PetscInt> &row = cells_[o];
    row.assign(1, c);
    row.insert(row.end(), neighbours[c].begin(), neighbours[c].end());
    std::sort(row.begin(), row.end(), [this](PetscInt x, PetscInt y) { return index_[x] < index_[y]; });
    row.erase(std::unique(row.begin(), row.end()), row.end());
    for (PetscInt s : row)
      PetscCheck(index_[s] >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "A face neighbour of an owned cell has no row");
    offset_[o + 1] = offset_[o] + row.size();
    rows_[o] = index_[c];
  }
  values_.assign(offset_.back(), 0.0);
  return 0;
}

double &CompactBlock::at(PetscInt row, PetscInt column) {
  const size_t o = ownedOrder_[row];
  const std::vector<PetscInt> &cells = cells_[o];
  size_t p = 0;
  while (cells[p] != column) ++p; // a cell's own row holds every cell a face flux couples it to
  return values_[offset_[o] + p];
}

void CompactBlock::clearRow(PetscInt row) {
  const size_t o = ownedOrder_[row];
  std::fill(values_.begin() + offset_[o], values_.begin() + offset_[o + 1], 0.0);
}

PetscErrorCode CompactBlock::createMatrix(Mat *M) const {
  const PetscInt m = (PetscInt)rows_.size();
  std::vector<PetscInt> diagonal(m, 0), offDiagonal(m, 0);
  for (PetscInt o = 0; o < m; ++o)
    for (PetscInt s : cells_[o])
      ++(index_[s] >= first_ && index_[s] < first_ + m ? diagonal : offDiagonal)[o];
  PetscCall(MatCreateAIJ(comm_, m, m, PETSC_DETERMINE, PETSC_DETERMINE, 0, diagonal.data(), 0,
                         offDiagonal.data(), M));
  PetscCall(MatSetOption(*M, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  PetscCall(MatSetOption(*M, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));
  PetscCall(assemble(*M));
  return 0;
}

PetscErrorCode CompactBlock::assemble(Mat M) const {
  std::vector<PetscInt> columns;
  for (size_t o = 0; o < rows_.size(); ++o) {
    columns.clear();
    for (PetscInt s : cells_[o]) columns.push_back(index_[s]);
    PetscCall(MatSetValues(M, 1, &rows_[o], (PetscInt)columns.size(), columns.data(), &values_[offset_[o]],
                           INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY));
  return 0;
}

} // namespace holdfast
