#pragma once
// A term of the mixture flow: continuity with its Rhie-Chow flux, fraction transport, momentum
// (convection and stress, transient and the balanced pressure-gravity force), porous resistance, a
// manufactured source, the Eulerian displacement, the elliptic solid velocity, the mean pressure level.
// A term gives the boundary values of its fields, face fluxes and cell residuals, and (when it owns a
// global unknown) its parts of the global rows: a boundary face's part sees the face as the fluxes did
// and their sum F, so that it can integrate the wall's force. It reads fields through the offsets it found by
// role or name when it was created, and sees what the flow and the earlier terms computed at a face (the
// cells' materials, the volume flux, the donor weight, the face fraction) in a FlowFace.
//
// A term is one file and exists once, as templates on the scalar type that FlowTermT forwards to for the
// residual and both derivative types; a face flux is one function for interior and boundary faces.
// MixtureFlow holds the terms a scene uses, in the order they publish face quantities (continuity, then
// the fraction, then the rest), and nothing of a term the scene does not use is allocated or evaluated.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "holdfast/Layout.hpp"
#include "holdfast/Physics.hpp"
#include "models/flow/BoundaryCondition.hpp"
#include "models/porous/PorousMedium.hpp"
#include <string>
#include <type_traits>
#include <vector>

namespace holdfast {

// One face as the flow's terms see it. On a boundary face the right state is the boundary state, the
// right cell and gradients are the cell's, and bc is the face's condition (null on interior faces).
template <class S> struct FlowFace {
  const FaceGeom &f;
  const CellGeom &cl, &cr;
  const S *UL, *UR, *QL, *QR;
  const S *BL, *BR; // the cells' reconstructed balanced force grad p - rho b (dim components each)
  const S *G;       // the global unknowns
  const BoundaryCondition *bc;
  const StepContext &ctx;
  bool boundary;
  double normalDistance; // |d| between the cells, d.n from the cell to a boundary face [m]
  // The cells' materials (the right cell's are the left's on a boundary face).
  S rhoL = 0.0, rhoR = 0.0;        // densities [kg/m^3]
  S muL = 0.0, muR = 0.0;          // viscosities of the stress model [Pa s]
  PorousMaterial mL = {}, mR = {}; // clear fluid: porosity 1, no resistance
  double nf = 1;                   // face porosity
  S rhoF = 0.0;                    // linear face density (the cell's on a boundary face)
  // Published by the terms, in their order.
  S Fv = 0.0;      // the Rhie-Chow volume flux [m^3/s] (continuity)
  S wL = 0.0;      // donor weight of the left cell, interior faces (continuity)
  S cf = 0.0;      // face value of the heavy phase's fraction (fraction transport)
  S rhoConv = 0.0; // density of the momentum mass flux: rhoF, or the fraction's face value's (fraction)
};

// One cell as the flow's terms see it.
template <class S> struct FlowCell {
  const CellGeom &c;
  const S *U, *Udot, *Q; // Udot and Q are null in cellGlobalResidual: a global row reads the state only
  const S *balanced;     // the reconstructed balanced force grad p - rho b (null in cellGlobalResidual)
  const S *G, *Gdot;     // the global unknowns and their rates (Gdot null in cellGlobalResidual)
  S heavy, heavyRate; // the heavy phase's fraction and its rate (0 without a fraction; 0 in the global rows)
  S rho;              // the cell's density [kg/m^3]
  const PorousMaterial &m;
  const StepContext &ctx;
  // Momentum source terms add force densities [N/m^3] here (dim components, null in cellGlobalResidual);
  // the flow integrates them over the cell into the velocity rows.
  S *force;
};

#define HOLDFAST_FLOW_TERM_KERNELS(S, SPEC)                                                                  \
  virtual void boundaryValues(const FaceGeom &, const BoundaryCondition &, const S *UP, S *UB) const SPEC;   \
  virtual void faceFlux(FlowFace<S> &, S *F) const SPEC;                                                     \
  virtual void cellResidual(const FlowCell<S> &, S *R) const SPEC;                                           \
  virtual void cellGlobalResidual(const FlowCell<S> &, S *RG) const SPEC;                                    \
  virtual void boundaryGlobalResidual(const FlowFace<S> &, const S *F, S *RG) const SPEC;                    \
  virtual void globalResidual(const S *G, const S *Gdot, const StepContext &, S *RG) const SPEC;

class FlowTerm {
public:
  virtual ~FlowTerm() = default;
  // The kernels a term has (a bit each), so that the flow calls it only where it adds something.
  enum Kernel : unsigned {
    kBoundaryValues = 1,
    kFaceFlux = 2,
    kCellResidual = 4,
    kCellGlobal = 8,
    kBoundaryGlobal = 16,
    kGlobal = 32
  };
  virtual unsigned kernels() const = 0;
  // Derived cell quantities written with each snapshot, from a cell's state and gradients (cellDerived
  // writes as many values as derivedFields has names).
  virtual std::vector<std::string> derivedFields() const { return {}; }
  // Does this term's face flux need the gradient of quantity q, if q is one of its fields' components?
  virtual bool faceReadsGradient(int) const { return true; }
  virtual void cellDerived(const double *, const double *, double *) const {}
  // The initial values of the global unknowns the term owns.
  virtual void initialGlobals(double *) const {}
  HOLDFAST_FLOW_TERM_KERNELS(double, = 0)
  HOLDFAST_FLOW_TERM_KERNELS(ADReal, = 0)
  HOLDFAST_FLOW_TERM_KERNELS(ADRealNarrow, = 0)
  HOLDFAST_FLOW_TERM_KERNELS(ADRealWide, = 0)
};

// Derived implements the kernels it has as templates (boundaryValuesT, faceFluxT, cellResidualT, and
// cellGlobalResidualT, boundaryGlobalResidualT, globalResidualT when it owns a global unknown); the
// defaults do nothing, and kernels() tells which ones Derived has by whether it hides the default.
template <class Derived> class FlowTermT : public FlowTerm {
  const Derived &self() const { return static_cast<const Derived &>(*this); }

public:
  unsigned kernels() const override {
    using B = FlowTermT<Derived>;
    auto has = [](auto own, auto base, unsigned bit) {
      return std::is_same_v<decltype(own), decltype(base)> ? 0u : bit;
    };
    return has(&Derived::template boundaryValuesT<double>, &B::template boundaryValuesT<double>,
               kBoundaryValues) |
           has(&Derived::template faceFluxT<double>, &B::template faceFluxT<double>, kFaceFlux) |
           has(&Derived::template cellResidualT<double>, &B::template cellResidualT<double>, kCellResidual) |
           has(&Derived::template cellGlobalResidualT<double>, &B::template cellGlobalResidualT<double>,
               kCellGlobal) |
           has(&Derived::template boundaryGlobalResidualT<double>,
               &B::template boundaryGlobalResidualT<double>, kBoundaryGlobal) |
           has(&Derived::template globalResidualT<double>, &B::template globalResidualT<double>, kGlobal);
  }
  template <class S>
  void boundaryValuesT(const FaceGeom &, const BoundaryCondition &, const S *, S *) const {}
  template <class S> void faceFluxT(FlowFace<S> &, S *) const {}
  template <class S> void cellResidualT(const FlowCell<S> &, S *) const {}
  template <class S> void cellGlobalResidualT(const FlowCell<S> &, S *) const {}
  template <class S> void boundaryGlobalResidualT(const FlowFace<S> &, const S *, S *) const {}
  template <class S> void globalResidualT(const S *, const S *, const StepContext &, S *) const {}
#define HOLDFAST_FLOW_TERM_FORWARD(S)                                                                        \
  void boundaryValues(const FaceGeom &f, const BoundaryCondition &bc, const S *UP, S *UB) const override {   \
    self().template boundaryValuesT<S>(f, bc, UP, UB);                                                       \
  }                                                                                                          \
  void faceFlux(FlowFace<S> &face, S *F) const override {                                                    \
    self().template faceFluxT<S>(face, F);                                                                   \
  }                                                                                                          \
  void cellResidual(const FlowCell<S> &cell, S *R) const override {                                          \
    self().template cellResidualT<S>(cell, R);                                                               \
  }                                                                                                          \
  void cellGlobalResidual(const FlowCell<S> &cell, S *RG) const override {                                   \
    self().template cellGlobalResidualT<S>(cell, RG);                                                        \
  }                                                                                                          \
  void boundaryGlobalResidual(const FlowFace<S> &face, const S *F, S *RG) const override {                   \
    self().template boundaryGlobalResidualT<S>(face, F, RG);                                                 \
  }                                                                                                          \
  void globalResidual(const S *G, const S *Gdot, const StepContext &ctx, S *RG) const override {             \
    self().template globalResidualT<S>(G, Gdot, ctx, RG);                                                    \
  }
  HOLDFAST_FLOW_TERM_FORWARD(double)
  HOLDFAST_FLOW_TERM_FORWARD(ADReal)
  HOLDFAST_FLOW_TERM_FORWARD(ADRealNarrow)
  HOLDFAST_FLOW_TERM_FORWARD(ADRealWide)
#undef HOLDFAST_FLOW_TERM_FORWARD
};

} // namespace holdfast
