#pragma once
// Residual and Jacobian assembly over the faces and cells of the local mesh.
//
// Gradients are least-squares reconstructions of the physics' face differences. The Jacobian is
// forward AD in two levels: each cell's gradients are differentiated with respect to its own and
// its neighbours' unknowns, each face flux with respect to its two cells' unknowns and gradients,
// and the chain rule joins them. The result is the exact derivative of the residual (two face rings
// wide), assembled into an AIJ matrix preallocated for exactly that stencil.
#include "holdfast/Mesh.hpp"
#include "holdfast/Physics.hpp"
#include <petscmat.h>
#include <vector>

namespace holdfast {

class Assembler {
public:
  Assembler(Mesh &mesh, Physics &physics);
  PetscErrorCode setUp();
  // U: local (ghosted) state array; Udot and F: arrays of global vectors (owned cells only).
  PetscErrorCode residual(const StepContext &ctx, const PetscScalar *U, const PetscScalar *Udot,
                          PetscScalar *F);
  PetscErrorCode jacobian(const StepContext &ctx, PetscReal shift, const PetscScalar *U,
                          const PetscScalar *Udot, Mat J);
  PetscErrorCode createMatrix(Mat *J);

  // Reconstructed gradients of every cell of a local state (nq*dim per cell, as the kernels' Q).
  const double *cellGradients(const PetscScalar *U, const StepContext &ctx) {
    gradients(U, ctx);
    return Q_.data();
  }
  int numGradientValues() const { return nq_ * dim_; }

  PetscInt ownedIndex(PetscInt cell) const { return ownedIndex_[cell]; } // into a global vector array
  PetscInt localIndex(PetscInt cell) const { return localIndex_[cell]; } // into a local vector array
  const std::vector<PetscInt> &neighbours(PetscInt cell) const { return neighbours_[cell]; }

private:
  void gradients(const PetscScalar *U, const StepContext &ctx);
  void gradientDerivatives(const PetscScalar *U, const StepContext &ctx);
  const double *cellState(const PetscScalar *U, PetscInt c) const { return &U[localIndex_[c]]; }

  Mesh &mesh_;
  Physics &phys_;
  int dim_, nc_, nq_;
  PetscInt pinCell_ = -1; // local cell whose pinned component carries the gauge condition
  std::vector<PetscInt> localIndex_, ownedIndex_;
  std::vector<std::vector<PetscInt>> neighbours_; // per cell, the other cell of each interior face
  std::vector<double> minv_;                      // per cell and quantity: inverse LSQ matrix (dim x dim)
  std::vector<double> gradientSums_;              // per cell: sum_f w d delta, before the inverse
  std::vector<double> Q_;                         // per cell: nq*dim gradients
  std::vector<double> dQ_;                        // per cell: (nq*dim) x ((1 + nneigh) * nc)
  std::vector<size_t> dQOffset_;
  std::vector<std::vector<PetscInt>> stencil_; // per owned cell: the cells its equations depend on, sorted
  std::vector<double> rowBlock_;               // per owned cell: its Jacobian rows over its stencil
  std::vector<size_t> rowOffset_;
};

} // namespace holdfast
