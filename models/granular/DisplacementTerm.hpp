#pragma once
// The Eulerian displacement of the soil (thesis 3.1.5, 3.33) as a term of the flow: the field
// displacement, carried by the soil velocity c_S v (3.34) or, when the scene has the field
// solid_velocity, by the elliptic solid velocity (5.3); zero on walls (5.2.2). Its snapshots add the
// Euler-Almansi strain norms and det F (EulerianStrain).
#include "models/flow/FlowTerm.hpp"
#include "models/flow/UpwindWeight.hpp"
#include "models/granular/DisplacementTransport.hpp"
#include <memory>
#include <petscsys.h>

namespace holdfast {

class DisplacementTerm : public FlowTermT<DisplacementTerm> {
public:
  // Reads -granular_displacement_form and _scheme and adds the field; the flow's smoothed upwind switch
  // (which outlives the term) weighs the faces of the solid velocity's flux.
  static PetscErrorCode create(MPI_Comm comm, Layout *layout, const UpwindWeight *upwind,
                               std::unique_ptr<FlowTerm> *term);

  std::vector<std::string> derivedFields() const override {
    return {"strain_norm", "strain_norm_textbook", "det_F"};
  }
  void cellDerived(const double *U, const double *Q, double *out) const override;

  // Only QUICK's face value reads the displacement gradient.
  bool faceReadsGradient(int q) const override {
    return q < iu_ || q >= iu_ + dim_ || transport_.scheme.kind == ConvectionKind::Quick;
  }
  template <class S>
  void boundaryValuesT(const FaceGeom &, const BoundaryCondition &bc, const S *, S *UB) const {
    if (bc.kind == BoundaryKind::Wall)
      for (int k = 0; k < dim_; ++k) UB[iu_ + k] = 0.0;
  }
  template <class S> void faceFluxT(const FlowFace<S> &face, S *F) const {
    const FaceGeom &f = face.f;
    if (face.boundary) {
      const S FS = carrierFlux(f, face.cf, face.Fv, &face.UR[is_ >= 0 ? is_ : 0]);
      transport_.boundaryFlux(FS, &face.UL[iu_], &face.UR[iu_], dim_, &F[iu_]);
      return;
    }
    S vSf[3];
    for (int k = 0; k < dim_ && is_ >= 0; ++k)
      vSf[k] = (1.0 - f.lambda) * face.UL[is_ + k] + f.lambda * face.UR[is_ + k];
    const S FS = carrierFlux(f, face.cf, face.Fv, vSf);
    const S wS = is_ >= 0 ? upwind_->left(FS, f.area) : face.wL;
    transport_.faceFlux(FS, &face.UL[iu_], &face.UR[iu_], &face.QL[iu_ * dim_], &face.QR[iu_ * dim_], f, wS,
                        dim_, &F[iu_]);
  }
  // du/dt = v^S: c_S v (div v^S = c_S div v + v.grad c_S) or the elliptic one.
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *R) const {
    const S *U = cell.U, *Q = cell.Q;
    S vS[3], divVS = 0.0;
    for (int i = 0; i < dim_; ++i) {
      vS[i] = is_ >= 0 ? U[is_ + i] : S(cell.heavy * U[iv_ + i]);
      divVS += is_ >= 0 ? Q[(is_ + i) * dim_ + i]
                        : S(cell.heavy * Q[(iv_ + i) * dim_ + i] + U[iv_ + i] * Q[ic_ * dim_ + i]);
    }
    transport_.cellResidual(cell.c.volume, &U[iu_], &cell.Udot[iu_], vS, divVS, dim_, &R[iu_]);
  }

private:
  // The volume flux through a face that carries the displacement: the soil's, c_f F (3.34), or that of the
  // elliptic solid velocity with face value vSf, vSf.n A.
  template <class S> S carrierFlux(const FaceGeom &f, const S &cf, const S &Fv, const S *vSf) const {
    if (is_ < 0) return cf * Fv;
    S FS = 0.0;
    for (int k = 0; k < dim_; ++k) FS += vSf[k] * f.n[k] * f.area;
    return FS;
  }

  DisplacementTransport transport_;
  const UpwindWeight *upwind_ = nullptr;
  // offsets of the velocity, the heavy phase's fraction, the displacement and the solid velocity (-1: none)
  int dim_ = 2, iv_ = 0, ic_ = 0, iu_ = 0, is_ = -1;
};

} // namespace holdfast
