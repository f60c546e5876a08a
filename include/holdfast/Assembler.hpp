#pragma once
// Residual and Jacobian assembly over the faces and cells of the local mesh.
//
// Gradients are least-squares reconstructions of the physics' face differences. The Jacobian is
// forward AD in two levels: each cell's gradients are differentiated with respect to its own and
// its neighbours' unknowns, each face flux with respect to its two cells' unknowns and gradients,
// and the chain rule joins them. The result is the exact derivative of the residual (two face rings
// wide), assembled into an AIJ matrix preallocated for exactly that stencil.
#include "holdfast/CompactBlock.hpp"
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
  // J: the exact Jacobian; P (optional): a matrix made by createMatrix(&P, Stencil::OneRing), given the
  // same derivatives summed into its pattern. With the followers split off (splitFollowers), J and P are
  // the leaders' matrices, whose follower rows are the identity, and followers (optional) is the
  // followers' own.
  PetscErrorCode jacobian(const StepContext &ctx, PetscReal shift, const PetscScalar *U,
                          const PetscScalar *Udot, Mat J, Mat P = nullptr, Mat followers = nullptr);
  // Exact: the residual's whole stencil (two face rings). OneRing: a cell's rows on the columns of the cell
  // and its face neighbours only (and the globals'), each second-ring entry summed into the neighbour it
  // comes through: a preconditioning matrix whose factors fill far less than the exact Jacobian's.
  enum class Stencil { Exact, OneRing };
  // Which entries a matrix holds: all; the leaders' (every field but the followers, FieldInfo::follower)
  // among themselves and the followers' diagonal; or the followers' among themselves. A follower is read by
  // no leader's equation, so the leaders' matrix misses nothing Newton needs while the followers are held.
  enum class Part { All, Leaders, Followers };
  PetscErrorCode createMatrix(Mat *J, Stencil stencil = Stencil::Exact, Part part = Part::All);
  // The compact block of one component (CompactBlock), which each jacobian() then fills too. M is the
  // caller's, and must outlive the Jacobians.
  PetscErrorCode createCompactBlock(int component, Mat *M);
  // The followers solved apart from the leaders: jacobian() then fills the Leaders and Followers parts, and
  // with the followers' matrix checks that no leader's equation reads a follower.
  void splitFollowers(bool split) { split_ = split; }
  // Leaves the cells' and the globals' couplings out of the Jacobian (a partitioned iteration: each Newton
  // step moves the cells with the globals frozen and the globals with the cells frozen).
  void decoupleGlobals(bool decouple) { decoupleGlobals_ = decouple; }

  // Reconstructed gradients of every cell of a local state (nq*dim per cell, as the kernels' Q).
  PetscErrorCode cellGradients(const PetscScalar *U, const StepContext &ctx, const double **Q) {
    PetscCall(loadGlobals(U, nullptr));
    gradients(U, ctx);
    *Q = Q_.data();
    return 0;
  }
  int numGradientValues() const { return nq_ * dim_; }

  // The global unknowns of a global vector, on every rank; and setting them (the same G on every rank).
  PetscErrorCode globalValues(Vec U, std::vector<double> *G) const;
  void setGlobalValues(PetscScalar *u, const double *G) const {
    for (int k = 0; k < ng_ && gOwned_ >= 0; ++k) u[gOwned_ + k] = G[k];
  }

  PetscInt ownedIndex(PetscInt cell) const { return ownedIndex_[cell]; } // into a global vector array
  PetscInt localIndex(PetscInt cell) const { return localIndex_[cell]; } // into a local vector array
  const std::vector<PetscInt> &neighbours(PetscInt cell) const { return neighbours_[cell]; }

private:
  void gradients(const PetscScalar *U, const StepContext &ctx);
  template <class AD> void gradientDerivatives(const PetscScalar *U, const StepContext &ctx);
  // The columns one AD pass over the faces and cells differentiates by: a part's (Part) cell components
  // and, but for the followers', the globals; and the rows it fills. A gradient entry is seeded where its
  // derivative (dQ_) by one of those columns is nonzero in some cell, so that the leaders' pass of the hold
  // fits the narrow type: Forward AD costs about as many derivatives as it carries.
  struct Seeds {
    std::vector<int> components; // the seeded cell components, in order
    std::vector<int> position;   // per component: its place among them, -1 if not seeded
    std::vector<int> flux, cell; // the gradient entries seeded at faces and at cells
    // the rows a pass fills: the leaders' leaves the followers' out (their rows become the identity)
    std::vector<int> rows;
    bool globals = true;
    int count = 0; // derivatives of the largest local stencil: the derivative type (AD.hpp)
  };
  PetscErrorCode seedsOf(Part part, Seeds *seeds) const; // after gradientDerivatives
  PetscErrorCode derivativesOf(Part part, const StepContext &ctx, PetscReal shift, const PetscScalar *U,
                               const PetscScalar *Udot); // into rows_
  template <class AD>
  PetscErrorCode derivativesT(const StepContext &ctx, PetscReal shift, const PetscScalar *U,
                              const PetscScalar *Udot, const Seeds &seeds);
  const double *cellState(const PetscScalar *U, PetscInt c) const { return &U[localIndex_[c]]; }
  // Does a matrix of this part hold the entry of component r of a cell (or a global row, r < 0) and
  // component j of a cell (or a global column, j < 0); same: the same cell and component.
  bool holds(Part part, int r, int j, bool same) const;
  PetscErrorCode checkFollowersUnread() const; // no leader's row depends on a follower
  void holdFollowerRows();                     // the leaders' matrices' follower rows: the identity
  // G_ from a local state and the rates from a global vector's array (null: zero), on every rank
  PetscErrorCode loadGlobals(const PetscScalar *U, const PetscScalar *Udot);
  PetscInt cellGlobal(PetscInt c) const { return globalDof_[localIndex_[c]]; } // its first unknown's
  bool globalOrder(PetscInt a, PetscInt b) const { return cellGlobal(a) < cellGlobal(b); } // of cells
  size_t stencilPosition(PetscInt c, PetscInt s) const; // of cell s in owned cell c's stencil
  void buildBlockPlans();                               // faceBlock_, cellBlock_ and their places
  void buildRing();                                     // ringCells_, ringPosition_
  // Row r of owned cell o (its place in ownedCells_) as a matrix of this stencil and part holds it: its
  // values in the order of their global columns and, if asked, the columns.
  void rowOf(size_t o, int r, Stencil stencil, Part part, std::vector<PetscScalar> *values,
             std::vector<PetscInt> *columns) const;
  PetscErrorCode addGlobalRows(Mat M, Part part); // this rank's parts of the global rows, added
  PetscErrorCode assemble(Mat M);                 // rows_ written into M by the pattern createMatrix gave it
  PetscErrorCode sumRingInPlace(Mat M);           // assemble's way for a serial one-ring matrix
  double *rowStorage();                           // rowBlock_, allocated
  // Does M, a serial matrix of the whole exact stencil without globals, hold the row blocks as its values?
  PetscErrorCode holdsRowBlocks(Mat M, bool *yes) const;

  Mesh &mesh_;
  Physics &phys_;
  int dim_, nc_, nq_;
  PetscInt pinCell_ = -1; // local cell whose pinned component carries the gauge condition
  int gradientSeeds_ = 0; // derivatives of the largest cell's gradients: their derivative type (AD.hpp)
  int maxNeighbours_ = 0; // the most face neighbours of any cell, on any rank
  std::vector<int> fluxGradients_, cellGradients_; // gradient entries (q * dim + k) seeded at faces, cells
  // Global unknowns: ng_ of them, held by the first rank at local offset gLocal_ and owned offset gOwned_
  // (-1 elsewhere), global index gIndex_ everywhere; their values and rates G_ (2 ng_), broadcast at each
  // evaluation.
  int ng_ = 0;
  bool decoupleGlobals_ = false;
  bool split_ = false;         // splitFollowers
  std::vector<char> follower_; // per component: a follower's
  PetscInt gLocal_ = -1, gOwned_ = -1, gIndex_ = -1;
  std::vector<double> G_;
  std::vector<PetscInt> ownedCells_; // the owned cells in order: the rows of the global-coupling blocks
  std::vector<PetscInt> ownedOrder_; // per local cell, its place in ownedCells_ (-1: not owned)
  // per owned cell, the cells its part of the global rows depends on (sorted), and where that part starts
  std::vector<std::vector<PetscInt>> globalStencil_;
  std::vector<size_t> globalStencilOffset_;
  size_t globalCoupling_ = 0; // where in the row blocks the global-coupling values start
  std::vector<PetscInt> localIndex_, ownedIndex_;
  std::vector<std::vector<PetscInt>> neighbours_; // per cell, the other cell of each interior face
  std::vector<double> minv_;                      // per cell and quantity: inverse LSQ matrix (dim x dim)
  std::vector<double> gradientSums_;              // per cell: sum_f w d delta, before the inverse
  std::vector<double> Q_;                         // per cell: nq*dim gradients
  // The gradients' nonzero derivatives: by unknown comp of the cell (slot 0) or of its neighbour slot (1, 2,
  // ... in neighbours_' order), or by global comp (slot -1). A gradient entry reads a field or two of a few
  // cells, so a dense row over the cells' unknowns would be mostly zeros.
  struct GradientDerivative {
    int slot, comp;
    double value;
  };
  std::vector<GradientDerivative> dQ_;
  std::vector<size_t> dQRow_; // per cell and gradient entry (q * dim + k), where its derivatives start in dQ_
  std::vector<std::vector<PetscInt>>
      stencil_; // per owned cell: the cells its equations read, in global order
  // per owned cell: its Jacobian rows over its stencil; then, with global unknowns, per owned cell the
  // columns of the globals in its rows (nc x ng), per owned cell its columns in the global rows (ng x its
  // global stencil's unknowns),
  // and this rank's part of the global rows' own columns (ng x ng)
  // Allocated at the first pass that needs it (rowStorage): a pass into a matrix that holds the row blocks
  // itself (holdsRowBlocks) writes into the matrix's values instead. rows_: where the last pass wrote.
  std::vector<double> rowBlock_;
  size_t rowBlockSize_ = 0;
  double *rows_ = nullptr;
  std::vector<size_t> rowOffset_;
  // The local blocks an AD pass adds into the row blocks, fixed by the mesh, so that no pass searches a
  // stencil: per face, its two cells and their neighbours; per owned cell, itself and its neighbours (each
  // cell once, in blockCells_ from start on). placeLeft_ and placeRight_ hold, per entry of blockCells_,
  // its place in the stencil of the face's left (or the owned cell) and right cell, where that is owned.
  struct BlockPlan {
    size_t start = 0, count = 0;
  };
  std::vector<BlockPlan> faceBlock_, cellBlock_; // per face; per local cell
  std::vector<PetscInt> blockCells_;
  std::vector<uint32_t> placeLeft_, placeRight_;
  std::vector<PetscInt> globalDof_; // the global number of each local unknown
  // per owned cell, the cells of a one-ring matrix's rows (in global order), and for each cell of its
  // stencil the place of the ring cell its entries are summed into
  std::vector<std::vector<PetscInt>> ringCells_;
  std::vector<std::vector<int>> ringPosition_;
  mutable std::vector<double> rowSum_; // rowOf's work array
  CompactBlock compact_;
  Mat compactMatrix_ = nullptr;
};

} // namespace holdfast
