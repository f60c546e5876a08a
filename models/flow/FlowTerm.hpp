#pragma once
// A term of the mixture flow that owns fields of its own (the Eulerian displacement, the elliptic solid
// velocity; next, the skeleton's velocity set and the elastic stress): it gives its fields' boundary
// values, face fluxes and cell residuals, reads the flow's fields by name, and sees what the flow computed
// at a face (volume flux, donor weight, face fraction). A term is one file and exists once, as templates
// on the scalar type that FlowTermT forwards to for the residual and both derivative types. MixtureFlow
// holds the terms a scene uses, and nothing of a term the scene does not use is allocated or evaluated.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "holdfast/Layout.hpp"
#include "holdfast/Physics.hpp"
#include "models/flow/BoundaryCondition.hpp"
#include <string>
#include <vector>

namespace holdfast {

// One face as the flow's terms see it. On a boundary face the right state is the boundary state and
// the right gradients are the cell's.
template <class S> struct FlowFace {
  const FaceGeom &f;
  const S *UL, *UR, *QL, *QR;
  const S *G; // the global unknowns
  bool boundary;
  double normalDistance; // |d| between the cells, d.n from the cell to a boundary face [m]
  S Fv;                  // the Rhie-Chow volume flux [m^3/s]
  S wL;                  // donor weight of the left cell (interior faces)
  S cf;                  // face value of the heavy phase's fraction
};

// One cell as the flow's terms see it.
template <class S> struct FlowCell {
  const CellGeom &c;
  const S *U, *Udot, *Q; // Udot and Q are null in cellGlobalResidual: a global row reads the state only
  const S *G, *Gdot;     // the global unknowns and their rates (Gdot null in cellGlobalResidual)
  S heavy;               // the heavy phase's fraction
  const StepContext &ctx;
};

#define HOLDFAST_FLOW_TERM_KERNELS(S, SPEC)                                                                  \
  virtual void boundaryValues(const FaceGeom &, const BoundaryCondition &, const S *UP, S *UB) const SPEC;   \
  virtual void faceFlux(const FlowFace<S> &, S *F) const SPEC;                                               \
  virtual void cellResidual(const FlowCell<S> &, S *R) const SPEC;                                           \
  virtual void cellGlobalResidual(const FlowCell<S> &, S *RG) const SPEC;

class FlowTerm {
public:
  virtual ~FlowTerm() = default;
  // Derived cell quantities written with each snapshot, from a cell's state and gradients (cellDerived
  // writes as many values as derivedFields has names).
  virtual std::vector<std::string> derivedFields() const { return {}; }
  // Does this term's face flux need the gradient of quantity q, if q is one of its fields' components?
  virtual bool faceReadsGradient(int) const { return true; }
  virtual void cellDerived(const double *, const double *, double *) const {}
  HOLDFAST_FLOW_TERM_KERNELS(double, = 0)
  HOLDFAST_FLOW_TERM_KERNELS(ADReal, = 0)
  HOLDFAST_FLOW_TERM_KERNELS(ADRealWide, = 0)
};

// Derived implements boundaryValuesT, faceFluxT and cellResidualT once, as templates, and
// cellGlobalResidualT (its part of the global rows, a sum over the cells) when it owns a global unknown.
template <class Derived> class FlowTermT : public FlowTerm {
  const Derived &self() const { return static_cast<const Derived &>(*this); }

public:
  // Defaults for a term without boundary values, face fluxes or global rows of its own.
  template <class S>
  void boundaryValuesT(const FaceGeom &, const BoundaryCondition &, const S *, S *) const {}
  template <class S> void faceFluxT(const FlowFace<S> &, S *) const {}
  template <class S> void cellGlobalResidualT(const FlowCell<S> &, S *) const {}
#define HOLDFAST_FLOW_TERM_FORWARD(S)                                                                        \
  void boundaryValues(const FaceGeom &f, const BoundaryCondition &bc, const S *UP, S *UB) const override {   \
    self().template boundaryValuesT<S>(f, bc, UP, UB);                                                       \
  }                                                                                                          \
  void faceFlux(const FlowFace<S> &face, S *F) const override {                                              \
    self().template faceFluxT<S>(face, F);                                                                   \
  }                                                                                                          \
  void cellResidual(const FlowCell<S> &cell, S *R) const override {                                          \
    self().template cellResidualT<S>(cell, R);                                                               \
  }                                                                                                          \
  void cellGlobalResidual(const FlowCell<S> &cell, S *RG) const override {                                   \
    self().template cellGlobalResidualT<S>(cell, RG);                                                        \
  }
  HOLDFAST_FLOW_TERM_FORWARD(double)
  HOLDFAST_FLOW_TERM_FORWARD(ADReal)
  HOLDFAST_FLOW_TERM_FORWARD(ADRealWide)
#undef HOLDFAST_FLOW_TERM_FORWARD
};

} // namespace holdfast
