#pragma once
// The accumulated plastic strain of the soil, gamma_p = integral of lambda_dot dt along the soil's motion
// (lambda_dot = sqrt(2 eps:eps), thesis 3.19), as a term of the flow: the field plastic_strain, carried by
// the soil's velocity (SoilCarrier) in the advective form, D gamma_p/Dt = c_S lambda_dot. Where the soil
// moves as a block it stays near zero and where it shears it grows, so it draws shear bands however far
// the soil has moved; the Euler-Almansi norm of the Eulerian displacement stops meaning anything once
// the displacement is of the size of the body (docs/rolling-hold.md). A follower: no equation reads it.
// Boundary values are the cell's (zero gradient), so material entering through an opening carries the
// strain it had.
#include "models/flow/FlowTerm.hpp"
#include "models/granular/MaterialTransport.hpp"
#include "models/granular/GranularRheology.hpp"
#include "models/granular/SoilCarrier.hpp"
#include <memory>
#include <petscsys.h>

namespace holdfast {

class PlasticStrainTerm : public FlowTermT<PlasticStrainTerm> {
public:
  // Adds the field; the flow's smoothed upwind switch (which outlives the term) weighs the faces of an
  // elliptic solid velocity's flux. The rate's floor is the rheology's (-granular_strain_rate_floor,
  // listed by -help with it).
  static PetscErrorCode create(Layout *layout, const UpwindWeight *upwind, std::unique_ptr<FlowTerm> *term);

  bool faceReadsGradient(int q) const override { return q != ig_; } // an upwind face value
  template <class S> void faceFluxT(const FlowFace<S> &face, S *F) const {
    S wS;
    const S FS = carrier_.faceFlux(face, &wS);
    if (face.boundary)
      transport_.boundaryFlux(FS, &face.UL[ig_], &face.UL[ig_], 1, &F[ig_]);
    else
      transport_.faceFlux(FS, &face.UL[ig_], &face.UR[ig_], &face.QL[ig_ * dim_], &face.QR[ig_ * dim_],
                          face.f, wS, 1, dim_, &F[ig_]);
  }
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *R) const {
    S vS[3], divVS;
    carrier_.cellVelocity(cell, vS, &divVS);
    const S source = cell.heavy * PlasticStrainRate(&cell.Q[carrier_.iv * dim_], dim_, rateFloor_);
    transport_.cellResidual(cell.c.volume, &cell.U[ig_], &cell.Udot[ig_], &source, divVS, 1, &R[ig_]);
  }

private:
  double rateFloor_ = GranularRheology{}.strainRateFloor; // [1/s]
  MaterialTransport transport_{DisplacementForm::Advective, ConvectionScheme{ConvectionKind::Upwind}};
  SoilCarrier carrier_;
  int dim_ = 2, ig_ = 0; // the plastic strain's offset
};

} // namespace holdfast
