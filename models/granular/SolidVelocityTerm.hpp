#pragma once
// The elliptic solid velocity (thesis 5.3) as a term of the flow: the field solid_velocity, an auxiliary
// (algebraic) one, with c_S v^S - a_w lap v^S = c_S v (EllipticSolidVelocity); zero on walls (5.2.2),
// tangential on slip and symmetry faces.
#include "models/flow/FlowTerm.hpp"
#include "models/granular/EllipticSolidVelocity.hpp"
#include <memory>
#include <petscsys.h>

namespace holdfast {

class SolidVelocityTerm : public FlowTermT<SolidVelocityTerm> {
public:
  // Reads -granular_elliptic_aw and adds the field to the layout.
  static PetscErrorCode create(MPI_Comm comm, Layout *layout, std::unique_ptr<FlowTerm> *term);

  bool faceReadsGradient(int q) const override { return q < is_ || q >= is_ + dim_; } // a two-point flux
  template <class S>
  void boundaryValuesT(const FaceGeom &f, const BoundaryCondition &bc, const S *UP, S *UB) const {
    if (bc.kind == BoundaryKind::Wall)
      for (int k = 0; k < dim_; ++k) UB[is_ + k] = 0.0;
    if (bc.kind == BoundaryKind::Slip || bc.kind == BoundaryKind::Symmetry) {
      S vn = 0.0;
      for (int k = 0; k < dim_; ++k) vn += UP[is_ + k] * f.n[k];
      for (int k = 0; k < dim_; ++k) UB[is_ + k] = UP[is_ + k] - vn * f.n[k];
    }
  }
  template <class S> void faceFluxT(const FlowFace<S> &face, S *F) const {
    elliptic_.faceFlux(face.f.area, face.normalDistance, &face.UL[is_], &face.UR[is_], dim_, &F[is_]);
  }
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *R) const {
    elliptic_.cellResidual(cell.c.volume, cell.heavy, &cell.U[iv_], &cell.U[is_], dim_, &R[is_]);
  }

private:
  EllipticSolidVelocity elliptic_;
  int dim_ = 2, iv_ = 0, is_ = 0; // offsets of the velocity and of the solid velocity
};

} // namespace holdfast
