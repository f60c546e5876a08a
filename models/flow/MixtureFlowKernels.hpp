#pragma once
// Kernel bodies of MixtureFlow, included from MixtureFlow.hpp. Each is written once for both
// scalar types. Q holds cell gradients: Q[q*dim + k] = d(quantity q)/dx_k, where quantities
// 0..components-1 are the unknowns and quantity `components` is the balanced force grad p - rho g.

namespace holdfast {

template <class S>
void MixtureFlow::faceDifferencesT(const FaceGeom &f, const S *UL, const S *UR, const S *, S *delta) const {
  const int nc = layout_.components;
  for (int k = 0; k < nc; ++k) delta[k] = UR[k] - UL[k];
  const S rhoF = (1.0 - f.lambda) * mix_.rho(water(UL)) + f.lambda * mix_.rho(water(UR));
  delta[nc] = UR[ip_] - UL[ip_] + rhoF * body_.difference(f.d);
}

template <class S>
void MixtureFlow::boundaryState(const FaceGeom &f, const CellGeom &c, const S *UP, const StepContext &ctx,
                                S *UB) const {
  const BoundaryCondition &bc = bcs_[f.region];
  const int nc = layout_.components;
  for (int k = 0; k < nc; ++k) UB[k] = UP[k];
  S un = 0.0;
  for (int k = 0; k < dim_; ++k) un += UP[k] * f.n[k];
  switch (bc.kind) {
  case BoundaryKind::Wall:
  case BoundaryKind::Inlet:
    if (bc.exactVelocity) {
      double u[3], p;
      mms_.exact(f.x, ctx.time, dim_, u, &p);
      for (int k = 0; k < dim_; ++k) UB[k] = u[k];
    } else {
      // inlet velocities are superficial (Darcy) velocities whatever the porous formulation stores
      const double scale = bc.kind == BoundaryKind::Inlet && porous_.active()
                               ? porous_.fromSuperficial(porous_.at(c).porosity)
                               : 1.0;
      for (int k = 0; k < dim_; ++k) UB[k] = scale * bc.velocity[k];
    }
    break;
  case BoundaryKind::Slip:
  case BoundaryKind::Symmetry:
    for (int k = 0; k < dim_; ++k) UB[k] = UP[k] - un * f.n[k];
    break;
  case BoundaryKind::Outlet:
  case BoundaryKind::Outflow:
    break;
  }
  // Pressure: prescribed at outlets, hydrostatically extrapolated elsewhere.
  if (bc.fixesPressure()) {
    double r[3] = {0, 0, 0};
    for (int k = 0; k < dim_; ++k) r[k] = f.x[k] - bc.pressureOrigin[k];
    UB[ip_] = S(bc.pressure - bc.pressureDensity * body_.difference(r));
  } else
    UB[ip_] = UP[ip_] - mix_.rho(water(UP)) * body_.difference(f.d);
  for (const auto &t : terms_) t->boundaryValues(f, bc, UP, UB); // the terms' own fields
  // Water fraction: prescribed where fluid enters, zero gradient elsewhere.
  if (ic_ >= 0) {
    if (bc.kind == BoundaryKind::Inlet ||
        ((bc.kind == BoundaryKind::Outlet || bc.kind == BoundaryKind::Outflow) && value(un) < 0))
      UB[ic_] = S(bc.water);
  }
}

template <class S>
void MixtureFlow::boundaryDifferencesT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *,
                                       const StepContext &ctx, S *delta) const {
  const int nc = layout_.components;
  S UB[kMaxComponents];
  boundaryState(f, c, UP, ctx, UB);
  for (int k = 0; k < nc; ++k) delta[k] = UB[k] - UP[k];
  delta[nc] = UB[ip_] - UP[ip_] + mix_.rho(water(UP)) * body_.difference(f.d);
}

template <class S>
void MixtureFlow::interiorFluxT(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL,
                                const S *UR, const S *QL, const S *QR, const S *G, const StepContext &ctx,
                                S *F) const {
  const int nc = layout_.components, dim = dim_;
  const double lam = f.lambda, *n = f.n, *d = f.d, dist = f.dist;
  double dhat[3], dn = 0;
  for (int k = 0; k < dim; ++k) {
    dhat[k] = d[k] / dist;
    dn += dhat[k] * n[k];
  }
  const S cL = water(UL), cR = water(UR);
  const S rhoL = mix_.rho(cL), rhoR = mix_.rho(cR);
  // Porous material of both cells and the face (clear fluid: n = 1, no resistance, all scales 1).
  PorousMaterial mL, mR;
  if (porous_.active()) {
    mL = porous_.at(cl);
    mR = porous_.at(cr);
  }
  const double nf = PorousMedium::face(mL.porosity, mR.porosity, lam);
  const MomentumScales faceScale = porous_.faceScales(nf);
  // Continuity: Rhie-Chow volume flux (the Darcy flux; F2 stores v^F and multiplies by n_f).
  const S muL = cellViscosity(cl, UL, QL, ctx), muR = cellViscosity(cr, UR, QR, ctx);
  const S DL = rhieChow_.coefficient(cl, UL, dim, rhoL, muL, ctx.operatorStep(), porous_.cellScales(mL),
                                     porous_.resistance(mL, UL, dim));
  const S DR = rhieChow_.coefficient(cr, UR, dim, rhoR, muR, ctx.operatorStep(), porous_.cellScales(mR),
                                     porous_.resistance(mR, UR, dim));
  const S rhoF = (1.0 - lam) * rhoL + lam * rhoR;
  const S delta = UR[ip_] - UL[ip_] + rhoF * body_.difference(d);
  S un = 0.0, Bd = 0.0;
  for (int k = 0; k < dim; ++k) {
    un += ((1.0 - lam) * UL[k] + lam * UR[k]) * n[k];
    Bd += ((1.0 - lam) * QL[nc * dim + k] + lam * QR[nc * dim + k]) * dhat[k];
  }
  const S Fv = porous_.continuityScale(nf) *
               rhieChow_.flux(f.area, un, rhieChow_.faceCoefficient(DL, DR, lam), delta, Bd, dist);
  F[ip_] = Fv;
  // Donor weights of the left and right cell (smoothed upwind switch).
  const S wL = upwind_.left(Fv, f.area), wR = 1.0 - wL;
  const bool needL = value(wL) > 1e-15, needR = value(wR) > 1e-15;
  // Phase fraction: compressive face value; the same value sets the face density of the momentum
  // mass flux so that mass and momentum are transported consistently.
  S rhoConv = rhoF, cf = 0.0;
  if (ic_ >= 0) {
    double dLR[3], dRL[3];
    for (int k = 0; k < dim; ++k) {
      dLR[k] = d[k];
      dRL[k] = -d[k];
    }
    const S absF = (wL * Fv - wR * Fv) / nf; // smooth |F| of the pore velocity for the Courant number
    if (needL)
      cf += wL *
            fraction_.faceValue(cL, cR, &QL[ic_ * dim], dLR, dim, lam, S(absF * (ctx.timeStep / cl.volume)));
    if (needR)
      cf += wR * fraction_.faceValue(cR, cL, &QR[ic_ * dim], dRL, dim, 1.0 - lam,
                                     S(absF * (ctx.timeStep / cr.volume)));
    F[ic_] = porous_.fractionFluxScale(nf) * cf * Fv;
    rhoConv = mix_.rho(cf);
  }
  const FlowFace<S> face{f, UL, UR, QL, QR, G, false, dist, Fv, wL, cf};
  for (const auto &t : terms_) t->faceFlux(face, F);
  const S mdot = faceScale.convection * rhoConv * Fv;
  // Momentum: convection and viscous stress mu (grad u + grad u^T).n with non-orthogonal correction.
  // face viscosity from the cells' (a granular viscosity belongs to a cell's strain rate and pressure)
  const S muF = mms_.active ? S(mms_.viscosityAt(f.x)) : faceViscosity_.average(muL, muR, lam);
  for (int i = 0; i < dim; ++i) {
    const S ui = convection_.donorWeighted(UL[i], UR[i], &QL[i * dim], &QR[i * dim], d, dim, lam, wL);
    S normalGrad = (UR[i] - UL[i]) / (dist * dn), transposed = 0.0;
    for (int k = 0; k < dim; ++k) {
      const S gik = (1.0 - lam) * QL[i * dim + k] + lam * QR[i * dim + k];
      const S gki = (1.0 - lam) * QL[k * dim + i] + lam * QR[k * dim + i];
      normalGrad += (n[k] - dhat[k] / dn) * gik;
      transposed += gki * n[k];
    }
    F[i] = mdot * ui - faceScale.diffusion * f.area * muF * (normalGrad + transposed);
  }
}

template <class S>
void MixtureFlow::boundaryFluxT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,
                                const StepContext &ctx, S *F) const {
  const int nc = layout_.components, dim = dim_;
  const BoundaryCondition &bc = bcs_[f.region];
  S UB[kMaxComponents];
  boundaryState(f, c, UP, ctx, UB);
  const double *n = f.n, *d = f.d, dist = f.dist;
  PorousMaterial m;
  if (porous_.active()) m = porous_.at(c);
  const MomentumScales faceScale = porous_.faceScales(m.porosity);
  double dperp = 0;
  for (int k = 0; k < dim; ++k) dperp += d[k] * n[k];
  const S cP = water(UP), rhoP = mix_.rho(cP);
  S Fv = 0.0;
  if (bc.kind == BoundaryKind::Inlet || bc.kind == BoundaryKind::Outflow) {
    for (int k = 0; k < dim; ++k) Fv += UB[k] * n[k] * f.area;
    Fv *= porous_.continuityScale(m.porosity);
  } else if (bc.kind == BoundaryKind::Outlet) {
    const S D = rhieChow_.coefficient(c, UP, dim, rhoP, cellViscosity(c, UP, QP, ctx), ctx.operatorStep(),
                                      porous_.cellScales(m), porous_.resistance(m, UP, dim));
    const S delta = UB[ip_] - UP[ip_] + rhoP * body_.difference(d);
    S un = 0.0, Bd = 0.0;
    for (int k = 0; k < dim; ++k) {
      un += UP[k] * n[k];
      Bd += QP[nc * dim + k] * d[k] / dist;
    }
    Fv = porous_.continuityScale(m.porosity) * rhieChow_.flux(f.area, un, D, delta, Bd, dist);
  }
  F[ip_] = Fv;
  const bool outflow = value(Fv) >= 0;
  S rhoConv = rhoP, cf = 0.0;
  if (ic_ >= 0) {
    cf = outflow ? cP : UB[ic_];
    F[ic_] = porous_.fractionFluxScale(m.porosity) * cf * Fv;
    rhoConv = mix_.rho(cf);
  }
  const FlowFace<S> face{f, UP, UB, QP, QP, G, true, dperp, Fv, S(0.0), cf};
  for (const auto &t : terms_) t->faceFlux(face, F);
  // Viscous stress: normal derivative from the face value, transposed part from the cell gradient.
  const S mu = mms_.active ? S(mms_.viscosityAt(f.x)) : cellViscosity(c, UP, QP, ctx);
  for (int i = 0; i < dim; ++i) {
    S transposed = 0.0;
    for (int k = 0; k < dim; ++k) transposed += QP[k * dim + i] * n[k];
    F[i] = faceScale.convection * rhoConv * Fv * (outflow ? UP[i] : UB[i]) -
           faceScale.diffusion * f.area * mu * ((UB[i] - UP[i]) / dperp + transposed);
  }
}

template <class S>
void MixtureFlow::cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *Q, const S *G,
                                const S *Gdot, const StepContext &ctx, S *R) const {
  const int nc = layout_.components;
  const S cw = water(U), rho = mix_.rho(cw);
  const S cdot = ic_ >= 0 ? Udot[ic_] : S(0.0);
  double source[3] = {0, 0, 0};
  if (mms_.active) mms_.momentumSource(c.x, ctx.time, dim_, source);
  PorousMaterial m;
  if (porous_.active()) m = porous_.at(c);
  const double added = porous_.addedMassScale(m), transient = porous_.cellScales(m).transient - added;
  const S kappa = porous_.resistance(m, U, dim_);
  // d(rho u)/dt = rho du/dt + u rho'(c) dc/dt, the added mass on rho du/dt only; pressure and gravity
  // through the balanced force; the porous resistance rho kappa u.
  for (int i = 0; i < dim_; ++i)
    R[i] = c.volume * (transient * (rho * Udot[i] + U[i] * mix_.drhodc(cw) * cdot) + added * rho * Udot[i] +
                       Q[nc * dim_ + i] + rho * kappa * U[i] - source[i]);
  R[ip_] = 0.0;
  if (ic_ >= 0) R[ic_] = c.volume * porous_.fractionStorage(m.porosity) * Udot[ic_];
  const FlowCell<S> cell{c, U, Udot, Q, G, Gdot, cw, ctx};
  for (const auto &t : terms_) t->cellResidual(cell, R);
}

template <class S>
void MixtureFlow::pinResidualT(const CellGeom &c, const S *U, const StepContext &ctx, S *R) const {
  R[ip_] = level_.pin(c, U[ip_], ctx.timeStep);
}

template <class S>
void MixtureFlow::cellGlobalResidualT(const CellGeom &c, const S *U, const S *G, const StepContext &ctx,
                                      S *RG) const {
  const FlowCell<S> cell{c, U, nullptr, nullptr, G, nullptr, water(U), ctx};
  for (const auto &t : terms_) t->cellGlobalResidual(cell, RG);
}

} // namespace holdfast
