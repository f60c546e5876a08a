#pragma once
// Transport of the heavy phase's volume fraction c (water, or the soil of ch. 3): d(n c)/dt + div(c F) = 0
// (PorousMedium has the thesis' alternative form) with the compressive HRIC face value on interior faces
// and the upwind value on boundary faces; fluid entering through an inlet or an open boundary carries the
// condition's fraction. The term adds the bounded field and publishes the face fraction, and with it the
// face density of the momentum mass flux, so that mass and momentum are transported consistently.
#include "models/flow/FlowTerm.hpp"
#include "models/flow/MixtureProperties.hpp"
#include "models/vof/HricFaceValue.hpp"
#include <memory>

namespace holdfast {

class FractionTransport : public FlowTermT<FractionTransport> {
public:
  // Reads -vof_scheme and -vof_hric_angle_exponent and adds the field `name`, bounded to [0, 1]. The
  // mixture and the porous medium are the flow's, which outlive the term.
  static PetscErrorCode create(MPI_Comm comm, const std::string &name, Layout *layout,
                               const MixtureProperties *mix, const PorousMedium *porous,
                               std::unique_ptr<FlowTerm> *term);

  template <class S>
  void boundaryValuesT(const FaceGeom &f, const BoundaryCondition &bc, const S *UP, S *UB) const {
    S un = 0.0;
    for (int k = 0; k < dim_; ++k) un += UP[iv_ + k] * f.n[k];
    if (bc.kind == BoundaryKind::Inlet ||
        ((bc.kind == BoundaryKind::Outlet || bc.kind == BoundaryKind::Outflow) && value(un) < 0))
      UB[ic_] = S(bc.water);
  }
  template <class S> void faceFluxT(FlowFace<S> &face, S *F) const {
    const FaceGeom &f = face.f;
    const S &Fv = face.Fv;
    S cf = 0.0;
    if (face.boundary)
      cf = value(Fv) >= 0 ? face.UL[ic_] : face.UR[ic_];
    else {
      const double lam = f.lambda;
      double dLR[3], dRL[3];
      for (int k = 0; k < dim_; ++k) {
        dLR[k] = f.d[k];
        dRL[k] = -f.d[k];
      }
      const S wL = face.wL, wR = 1.0 - wL;
      const S absF = (wL * Fv - wR * Fv) / face.nf; // smooth |F| of the pore velocity for the Courant number
      const double dt = face.ctx.timeStep;
      if (value(wL) > 1e-15)
        cf += wL * scheme_.faceValue(face.UL[ic_], face.UR[ic_], &face.QL[ic_ * dim_], dLR, dim_, lam,
                                     S(absF * (dt / face.cl.volume)));
      if (value(wR) > 1e-15)
        cf += wR * scheme_.faceValue(face.UR[ic_], face.UL[ic_], &face.QR[ic_ * dim_], dRL, dim_, 1.0 - lam,
                                     S(absF * (dt / face.cr.volume)));
    }
    F[ic_] = porous_->fractionFluxScale(face.nf) * cf * Fv;
    face.cf = cf;
    face.rhoConv = mix_->rho(cf);
  }
  template <class S> void cellResidualT(const FlowCell<S> &cell, S *R) const {
    R[ic_] = cell.c.volume * porous_->fractionStorage(cell.m.porosity) * cell.Udot[ic_];
  }

private:
  HricFaceValue scheme_;
  const MixtureProperties *mix_ = nullptr;
  const PorousMedium *porous_ = nullptr;
  int dim_ = 2, iv_ = 0, ic_ = 0; // offsets of the velocity and the fraction
};

} // namespace holdfast
