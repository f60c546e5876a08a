#pragma once
// One component's block of the Jacobian on the compact stencil (each cell and its face neighbours), with
// the derivatives that pass through the reconstructed gradients left out: the face fluxes' and the cells'
// direct derivatives by that component only.
//
// For the pressure this is SIMPLE's pressure-correction operator of a collocated scheme, the Laplacian
// sum_f A D_f / |d| of the Rhie-Chow flux's compact difference (interFoam's laplacian(rAU, p)): in
// A11 - A10 diag(A00)^-1 A01 the wide Laplacian of A10 diag(A00)^-1 A01 and the Rhie-Chow reconstruction's
// part of A11 nearly cancel, leaving the compact one. It costs no matrix product, and its five-point pattern
// (in 2D) keeps the algebraic multigrid's levels sparse, where the product's two-ring rows hold ~40 entries.
//
// The matrix's rows and columns are the component's unknowns in the order of their global numbers: the
// numbering of a field split's submatrix, so it can stand in for its Schur complement
// (-pc_fieldsplit_schur_precondition user).
#include <petscdm.h>
#include <petscmat.h>
#include <algorithm>
#include <vector>

namespace holdfast {

class CompactBlock {
public:
  // Per local cell: its first unknown's offset in a local vector and its global number (the order of the
  // latter is the matrix's order), and the other cells of its interior faces.
  PetscErrorCode setUp(DM dm, int component, const std::vector<PetscInt> &ownedCells,
                       const std::vector<PetscInt> &localIndex, const std::vector<PetscInt> &cellGlobal,
                       const std::vector<std::vector<PetscInt>> &neighbours);
  PetscErrorCode createMatrix(Mat *M) const;
  int component() const { return component_; } // -1 before setUp

  void zero() { std::fill(values_.begin(), values_.end(), 0.0); }
  // d(row cell's equation)/d(column cell's unknown); a row of a cell this rank does not own is skipped.
  void add(PetscInt row, PetscInt column, double value) {
    if (ownedOrder_[row] < 0) return;
    at(row, column) += value;
  }
  void clearRow(PetscInt row); // an owned cell's row, before its equation is replaced
  PetscErrorCode assemble(Mat M) const;

private:
  double &at(PetscInt row, PetscInt column);

  MPI_Comm comm_ = MPI_COMM_NULL;
  int component_ = -1;
  PetscInt first_ = 0;               // this rank's first row
  std::vector<PetscInt> index_;      // per local cell: its row in the matrix (-1: outside the stencil)
  std::vector<PetscInt> ownedOrder_; // per local cell: its place among the owned cells (-1: not owned)
  std::vector<std::vector<PetscInt>> cells_; // per owned cell: the cells of its row, in the matrix's order
  std::vector<size_t> offset_;               // per owned cell: where its row starts in values_
  std::vector<PetscInt> rows_;               // per owned cell: its row
  std::vector<double> values_;
};

} // namespace holdfast
