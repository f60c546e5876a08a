#pragma once
// Momentum of the mixture: d(rho v)/dt + div(rho v F) = div(mu (grad v + grad v^T)) - (grad p - rho b),
// per unit volume with the porous formulation's factors (PorousMedium). Faces: convection by the
// published mass flux rho_f F with the face value of ConvectionScheme, and the viscous stress of the
// stress model with the non-orthogonal correction (on a boundary face, the two-point normal derivative to
// the boundary value). Cells: d(rho v)/dt = rho dv/dt + v rho'(c) dc/dt (the added mass on rho dv/dt
// only) and the balanced force grad p - rho b, the reconstruction of the faces' balanced differences.
// Other momentum sources (porous resistance, a manufactured source, the rotating frame) are terms that
// add their force densities to the same cell.
#include "models/flow/ConvectionScheme.hpp"
#include "models/flow/FlowTerm.hpp"
#include "models/flow/MixtureProperties.hpp"
#include "models/flow/StressModel.hpp"
#include <memory>
#include <type_traits>

namespace holdfast {

class MomentumTerm : public FlowTermT<MomentumTerm> {
public:
  // Reads -flow_convection and -flow_blending. The mixture, porous medium and stress model are the
  // flow's, which outlive the term.
  static PetscErrorCode create(MPI_Comm comm, const Layout &layout, const MixtureProperties *mix,
                               const PorousMedium *porous, const StressModel *stress,
                               std::unique_ptr<FlowTerm> *term);

  template <class S> void faceFluxT(FlowFace<S> &face, S *F) const {
    const FaceGeom &f = face.f;
    const int dim = dim_;
    const S *UL = face.UL, *UR = face.UR, *QL = face.QL, *QR = face.QR;
    const double *n = f.n;
    const MomentumScales scale = porous_->faceScales(face.nf);
    const S mdot = scale.convection * face.rhoConv * face.Fv;
    const S muF = stress_->faceViscosity(face);
    S traction[3];       // (grad v + grad v^T).n with the two-point normal derivative
    if (face.boundary) { // upwind convection; the transposed part of the stress from the cell gradient
      const bool outflow = value(face.Fv) >= 0;
      for (int i = 0; i < dim; ++i) {
        S transposed = 0.0;
        for (int k = 0; k < dim; ++k) transposed += QL[(iv_ + k) * dim + i] * n[k];
        F[iv_ + i] = mdot * (outflow ? UL[iv_ + i] : UR[iv_ + i]);
        traction[i] = (UR[iv_ + i] - UL[iv_ + i]) / face.normalDistance + transposed;
      }
      addViscous(face, scale.diffusion * f.area, muF, traction, dim, F);
      return;
    }
    const double lam = f.lambda, *d = f.d, dist = f.dist;
    double dhat[3], dn = 0;
    for (int k = 0; k < dim; ++k) {
      dhat[k] = d[k] / dist;
      dn += dhat[k] * n[k];
    }
    for (int i = 0; i < dim; ++i) {
      const int vi = iv_ + i;
      const S ui =
          convection_.donorWeighted(UL[vi], UR[vi], &QL[vi * dim], &QR[vi * dim], d, dim, lam, face.wL);
      S normalGrad = (UR[vi] - UL[vi]) / (dist * dn), transposed = 0.0;
      for (int k = 0; k < dim; ++k) {
        const S gik = (1.0 - lam) * QL[vi * dim + k] + lam * QR[vi * dim + k];
        const S gki = (1.0 - lam) * QL[(iv_ + k) * dim + i] + lam * QR[(iv_ + k) * dim + i];
        normalGrad += (n[k] - dhat[k] / dn) * gik;
        transposed += gki * n[k];
      }
      F[vi] = mdot * ui;
      traction[i] = normalGrad + transposed;
    }
    addViscous(face, scale.diffusion * f.area, muF, traction, dim, F);
  }

  template <class S> void cellResidualT(const FlowCell<S> &cell, S *) const {
    const int dim = dim_;
    const double added = porous_->addedMassScale(cell.m),
                 transient = porous_->cellScales(cell.m).transient - added;
    const S &rho = cell.rho;
    for (int i = 0; i < dim; ++i)
      cell.force[i] += transient * (rho * cell.Udot[iv_ + i] +
                                    cell.U[iv_ + i] * mix_->drhodc(cell.heavy) * cell.heavyRate) +
                       added * rho * cell.Udot[iv_ + i] + cell.balanced[i];
  }

private:
  // F -= area mu_F traction, with the stress model's linearisation where it has one of its own; dim: the
  // traction's components, as the caller filled them
  template <class S>
  void addViscous(const FlowFace<S> &face, double area, const S &muF, const S *traction, int dim,
                  S *F) const {
    if constexpr (!std::is_same_v<S, double>) {
      double t[3] = {0, 0, 0}, w[3]; // a 2D traction has no third component
      for (int i = 0; i < dim; ++i) t[i] = value(traction[i]);
      if (stress_->linearisedTraction(face.f, face.ctx, t, w)) {
        const double mu = value(muF);
        for (int i = 0; i < dim; ++i) F[iv_ + i] -= area * (mu * traction[i] + (muF - mu) * w[i]);
        return;
      }
    }
    for (int i = 0; i < dim; ++i) F[iv_ + i] -= area * muF * traction[i];
  }

  ConvectionScheme convection_;
  const MixtureProperties *mix_ = nullptr;
  const PorousMedium *porous_ = nullptr;
  const StressModel *stress_ = nullptr;
  int dim_ = 2, iv_ = 0; // offset of the velocity
};

} // namespace holdfast
