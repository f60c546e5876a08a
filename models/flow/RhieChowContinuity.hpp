#pragma once
// Continuity, div v = 0 (the Darcy velocity's in a porous zone), with the Rhie-Chow volume flux of every
// face (RhieChowFlux): from the balanced difference of pressure and body force against its interpolated
// reconstruction, with the cells' momentum diagonals from their density, viscosity and porous material.
// Boundary faces carry the inlet's or outflow's velocity, the outlet's Rhie-Chow flux, nothing through
// walls. The term publishes the volume flux and the donor weight for the terms after it.
#include "models/flow/FlowTerm.hpp"
#include "models/flow/BodyForce.hpp"
#include "models/flow/RhieChowFlux.hpp"
#include "models/flow/UpwindWeight.hpp"
#include <memory>

namespace holdfast {

class RhieChowContinuity : public FlowTermT<RhieChowContinuity> {
public:
  // Reads -flow_rhiechow_*; harmonic: the default of the face coefficient. The porous medium, body force
  // and upwind switch are the flow's, which outlive the term.
  static PetscErrorCode create(MPI_Comm comm, const Layout &layout, bool harmonic, const PorousMedium *porous,
                               const BodyForce *body, const UpwindWeight *upwind,
                               std::unique_ptr<FlowTerm> *term);

  // The pressure enters through the balanced difference and its reconstruction, never its own gradient.
  bool faceReadsGradient(int q) const override { return q != ip_; }

  template <class S> void faceFluxT(FlowFace<S> &face, S *F) const {
    const FaceGeom &f = face.f;
    const int dim = dim_;
    const S *UL = face.UL, *UR = face.UR;
    const double *n = f.n, *d = f.d, dist = f.dist;
    S Fv = 0.0;
    if (face.boundary) {
      const BoundaryKind kind = face.bc->kind;
      if (kind == BoundaryKind::Inlet || kind == BoundaryKind::Outflow) {
        for (int k = 0; k < dim; ++k) Fv += UR[iv_ + k] * n[k] * f.area;
        Fv *= porous_->continuityScale(face.nf);
      } else if (kind == BoundaryKind::Outlet) {
        const S D = coefficient(face.cl, UL, face.rhoL, face.muL, face.mL, face.ctx);
        const S delta = UR[ip_] - UL[ip_] + body_->weight(face.rhoL, face.cl.x, d, face.G, face.ctx);
        S un = 0.0, Bd = 0.0;
        for (int k = 0; k < dim; ++k) {
          un += UL[iv_ + k] * n[k];
          Bd += face.BL[k] * d[k] / dist;
        }
        Fv = porous_->continuityScale(face.nf) * rhieChow_.flux(f.area, un, D, delta, Bd, dist);
      }
    } else {
      const double lam = f.lambda;
      const S DL = coefficient(face.cl, UL, face.rhoL, face.muL, face.mL, face.ctx);
      const S DR = coefficient(face.cr, UR, face.rhoR, face.muR, face.mR, face.ctx);
      const S delta = UR[ip_] - UL[ip_] + body_->weight(face.rhoF, face.cl.x, d, face.G, face.ctx);
      S un = 0.0, Bd = 0.0;
      for (int k = 0; k < dim; ++k) {
        un += ((1.0 - lam) * UL[iv_ + k] + lam * UR[iv_ + k]) * n[k];
        Bd += ((1.0 - lam) * face.BL[k] + lam * face.BR[k]) * (d[k] / dist);
      }
      Fv = porous_->continuityScale(face.nf) *
           rhieChow_.flux(f.area, un, rhieChow_.faceCoefficient(DL, DR, lam), delta, Bd, dist);
      face.wL = upwind_->left(Fv, f.area);
    }
    face.Fv = Fv;
    F[ip_] = Fv;
  }

private:
  template <class S>
  S coefficient(const CellGeom &c, const S *U, const S &rho, const S &mu, const PorousMaterial &m,
                const StepContext &ctx) const {
    return rhieChow_.coefficient(c, &U[iv_], dim_, rho, mu, ctx.operatorStep(), porous_->cellScales(m),
                                 porous_->resistance(m, &U[iv_], dim_));
  }

  RhieChowFlux rhieChow_;
  const PorousMedium *porous_ = nullptr;
  const BodyForce *body_ = nullptr;
  const UpwindWeight *upwind_ = nullptr;
  int dim_ = 2, iv_ = 0, ip_ = 0; // offsets of the velocity and the pressure
};

} // namespace holdfast
