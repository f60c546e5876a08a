#pragma once
// The Eulerian displacement of the soil (thesis 3.1.5, 3.33) as a term of the flow: the field
// displacement, carried by the soil velocity c_S v (3.34) or, when the scene has the field
// solid_velocity, by the elliptic solid velocity (5.3); zero on walls (5.2.2). Its snapshots add the
// Euler-Almansi strain norms and det F (EulerianStrain).
#include "models/flow/FlowTerm.hpp"
#include "models/granular/MaterialTransport.hpp"
#include "models/granular/SoilCarrier.hpp"
#include <algorithm>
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
    S wS;
    const S FS = carrier_.faceFlux(face, &wS);
    if (face.boundary)
      transport_.boundaryFlux(FS, &face.UL[iu_], &face.UR[iu_], dim_, &F[iu_]);
    else
      transport_.faceFlux(FS, &face.UL[iu_], &face.UR[iu_], &face.QL[iu_ * dim_], &face.QR[iu_ * dim_],
                          face.f, wS, dim_, dim_, &F[iu_]);
  }
  // du/dt = v^S: c_S v (div v^S = c_S div v + v.grad c_S) or the elliptic one.
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *R) const {
    S vS[3], divVS;
    carrier_.cellVelocity(cell, vS, &divVS);
    const int n = std::min(dim_, 3); // what vS holds: GCC's vectorised loop cannot tell otherwise
    transport_.cellResidual(cell.c.volume, &cell.U[iu_], &cell.Udot[iu_], vS, divVS, n, &R[iu_]);
  }

private:
  MaterialTransport transport_;
  SoilCarrier carrier_;
  int dim_ = 2, iu_ = 0; // the displacement's offset
};

} // namespace holdfast
