#pragma once
// Kernel bodies of MixtureFlow, included from MixtureFlow.hpp. Each is written once for every scalar
// type. Q holds cell gradients: Q[q*dim + k] = d(quantity q)/dx_k, where quantities
// 0..components-1 are the unknowns and quantity `components` is the balanced force grad p - rho g.

namespace holdfast {

template <class S>
void MixtureFlow::faceDifferencesT(const FaceGeom &f, const CellGeom &cl, const CellGeom &, const S *UL,
                                   const S *UR, const S *G, const StepContext &ctx, S *delta) const {
  const int nc = layout_.components;
  for (int k = 0; k < nc; ++k) delta[k] = UR[k] - UL[k];
  const S rhoF = (1.0 - f.lambda) * mix_.rho(heavy(UL)) + f.lambda * mix_.rho(heavy(UR));
  delta[nc] = UR[ip_] - UL[ip_] + body_.weight(rhoF, cl.x, f.d, G, ctx);
}

template <class S>
void MixtureFlow::boundaryState(const FaceGeom &f, const CellGeom &c, const S *UP, const S *G,
                                const StepContext &ctx, S *UB) const {
  const BoundaryCondition &bc = bcs_[f.region];
  const int nc = layout_.components;
  for (int k = 0; k < nc; ++k) UB[k] = UP[k];
  const S *vP = &UP[iv_];
  S *vB = &UB[iv_];
  S un = 0.0;
  for (int k = 0; k < dim_; ++k) un += vP[k] * f.n[k];
  switch (bc.kind) {
  case BoundaryKind::Wall:
  case BoundaryKind::Inlet:
    if (bc.exactVelocity) {
      double u[3], p;
      mms_.exact(f.x, ctx.time, dim_, u, &p);
      for (int k = 0; k < dim_; ++k) vB[k] = u[k];
    } else {
      // inlet velocities are superficial (Darcy) velocities whatever the porous formulation stores
      const double scale =
          bc.kind == BoundaryKind::Inlet ? porous_.fromSuperficial(material(c).porosity) : 1.0;
      for (int k = 0; k < dim_; ++k) vB[k] = scale * bc.velocity[k];
    }
    break;
  case BoundaryKind::Slip:
  case BoundaryKind::Symmetry:
    for (int k = 0; k < dim_; ++k) vB[k] = vP[k] - un * f.n[k];
    break;
  case BoundaryKind::Outlet:
  case BoundaryKind::Outflow:
    break;
  }
  // Pressure: prescribed at outlets, hydrostatically extrapolated elsewhere.
  if (bc.fixesPressure()) {
    double r[3] = {0, 0, 0};
    for (int k = 0; k < dim_; ++k) r[k] = f.x[k] - bc.pressureOrigin[k];
    UB[ip_] = S(bc.pressure) - body_.weight(S(bc.pressureDensity), bc.pressureOrigin, r, G, ctx);
    if (bc.totalPressure && value(un) < 0) UB[ip_] -= 0.5 * mix_.rho(S(bc.water)) * un * un;
  } else
    UB[ip_] = UP[ip_] - body_.weight(mix_.rho(heavy(UP)), c.x, f.d, G, ctx);
  for (const FlowTerm *t : boundaryValueTerms_) t->boundaryValues(f, bc, UP, UB); // the terms' own fields
}

template <class S>
void MixtureFlow::boundaryDifferencesT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *G,
                                       const StepContext &ctx, S *delta) const {
  const int nc = layout_.components;
  S UB[kMaxComponents];
  boundaryState(f, c, UP, G, ctx, UB);
  for (int k = 0; k < nc; ++k) delta[k] = UB[k] - UP[k];
  delta[nc] = UB[ip_] - UP[ip_] + body_.weight(mix_.rho(heavy(UP)), c.x, f.d, G, ctx);
}

template <class S>
FlowFace<S> MixtureFlow::face(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL,
                              const S *UR, const S *QL, const S *QR, const S *G, const BoundaryCondition *bc,
                              const StepContext &ctx) const {
  const bool boundary = bc != nullptr;
  double dperp = 0;
  for (int k = 0; k < dim_ && boundary; ++k) dperp += f.d[k] * f.n[k];
  const int balanced = layout_.components * dim_;
  FlowFace<S> face{f,
                   cl,
                   cr,
                   UL,
                   UR,
                   QL,
                   QR,
                   QL + balanced,
                   QR + balanced,
                   G,
                   bc,
                   ctx,
                   boundary,
                   boundary ? dperp : f.dist};
  face.rhoL = mix_.rho(heavy(UL));
  face.muL = stress_->cellViscosity(cl, UL, QL, heavy(UL), ctx);
  face.mL = material(cl);
  if (boundary) {
    face.rhoR = face.rhoL;
    face.muR = face.muL;
    face.mR = face.mL;
    face.nf = face.mL.porosity;
    face.rhoF = face.rhoL;
  } else {
    face.rhoR = mix_.rho(heavy(UR));
    face.muR = stress_->cellViscosity(cr, UR, QR, heavy(UR), ctx);
    face.mR = material(cr);
    face.nf = PorousMedium::face(face.mL.porosity, face.mR.porosity, f.lambda);
    face.rhoF = (1.0 - f.lambda) * face.rhoL + f.lambda * face.rhoR;
  }
  face.rhoConv = face.rhoF;
  return face;
}

template <class S>
void MixtureFlow::interiorFluxT(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL,
                                const S *UR, const S *QL, const S *QR, const S *G, const StepContext &ctx,
                                S *F) const {
  FlowFace<S> fc = face(f, cl, cr, UL, UR, QL, QR, G, (const BoundaryCondition *)nullptr, ctx);
  for (const FlowTerm *t : faceTerms_) t->faceFlux(fc, F);
}

template <class S>
FlowFace<S> MixtureFlow::boundaryFace(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP,
                                      const S *G, const StepContext &ctx, S *UB, S *F) const {
  boundaryState(f, c, UP, G, ctx, UB);
  FlowFace<S> fc = face(f, c, c, UP, (const S *)UB, QP, QP, G, &bcs_[f.region], ctx);
  for (const FlowTerm *t : faceTerms_) t->faceFlux(fc, F);
  return fc;
}

template <class S>
void MixtureFlow::boundaryFluxT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,
                                const StepContext &ctx, S *F) const {
  S UB[kMaxComponents];
  boundaryFace(f, c, UP, QP, G, ctx, UB, F);
}

template <class S>
void MixtureFlow::cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *Q, const S *G,
                                const S *Gdot, const StepContext &ctx, S *R) const {
  const int nc = layout_.components;
  for (int k = 0; k < nc; ++k) R[k] = 0.0;
  const S cw = heavy(U);
  const PorousMaterial m = material(c);
  S force[3] = {0.0, 0.0, 0.0};
  const FlowCell<S> cell{c, U, Udot, Q, Q + nc * dim_, G, Gdot, cw, heavy(Udot), mix_.rho(cw), m, ctx, force};
  for (const FlowTerm *t : cellTerms_) t->cellResidual(cell, R);
  for (int i = 0; i < dim_; ++i) R[iv_ + i] = c.volume * force[i];
}

template <class S>
void MixtureFlow::pinResidualT(const CellGeom &c, const S *U, const StepContext &ctx, S *R) const {
  R[ip_] = level_.pin(c, U[ip_], ctx.timeStep);
}

template <class S>
void MixtureFlow::cellGlobalResidualT(const CellGeom &c, const S *U, const S *G, const StepContext &ctx,
                                      S *RG) const {
  const S cw = heavy(U);
  const PorousMaterial m = material(c);
  const FlowCell<S> cell{c,  U,      nullptr,      nullptr, nullptr, G,      nullptr,
                         cw, S(0.0), mix_.rho(cw), m,       ctx,     nullptr};
  for (const FlowTerm *t : cellGlobalTerms_) t->cellGlobalResidual(cell, RG);
}

template <class S>
void MixtureFlow::boundaryGlobalResidualT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP,
                                          const S *G, const StepContext &ctx, S *RG) const {
  if (boundaryGlobalTerms_.empty()) return;
  S UB[kMaxComponents], F[kMaxComponents];
  for (S &v : F) v = 0.0;
  const FlowFace<S> fc = boundaryFace(f, c, UP, QP, G, ctx, UB, F);
  for (const FlowTerm *t : boundaryGlobalTerms_) t->boundaryGlobalResidual(fc, F, RG);
}

template <class S>
void MixtureFlow::globalResidualT(const S *G, const S *Gdot, const StepContext &ctx, S *RG) const {
  for (const FlowTerm *t : globalTerms_) t->globalResidual(G, Gdot, ctx, RG);
}

} // namespace holdfast
