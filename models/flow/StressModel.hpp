#pragma once
// The viscous stress of the momentum equation, mu (grad v + grad v^T), as a generalised Newtonian model:
// the viscosity of a cell from its state and velocity gradient, and of a face from its cells'. The
// Newtonian mixture, the regularised Drucker-Prager soil and the manufactured solution's mu(x) are the
// models; an elastic stress (thesis ch. 5) is a term of its own. The Rhie-Chow coefficient and the
// momentum flux read the same cell viscosities (FlowFace::muL, muR).
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "holdfast/Physics.hpp"
#include "models/flow/FaceViscosity.hpp"
#include <string>
#include <vector>

namespace holdfast {

#define HOLDFAST_STRESS_KERNELS(S, SPEC)                                                                     \
  virtual S cellViscosity(const CellGeom &, const S *U, const S *Q, const S &heavy, const StepContext &)     \
      const SPEC;                                                                                            \
  virtual S faceViscosity(const FaceGeom &, const S &muL, const S &muR, bool boundary) const SPEC;

class StressModel {
public:
  virtual ~StressModel() = default;
  FaceViscosity
      faceAverage; // the face viscosity from the cells' on interior faces (unless a model has its own)
  // Snapshot quantities of the model (a strain rate, the viscosity), as FlowTerm's.
  virtual std::vector<std::string> derivedFields() const { return {}; }
  virtual void cellDerived(const CellGeom &, const double *, const double *, double, double *) const {}
  HOLDFAST_STRESS_KERNELS(double, = 0)
  HOLDFAST_STRESS_KERNELS(ADReal, = 0)
  HOLDFAST_STRESS_KERNELS(ADRealWide, = 0)
};

// Derived implements cellViscosityT; the face viscosity is the average of the cells' on interior faces
// and the cell's own on boundary faces, unless Derived hides faceViscosityT.
template <class Derived> class StressModelT : public StressModel {
  const Derived &self() const { return static_cast<const Derived &>(*this); }

public:
  template <class S> S faceViscosityT(const FaceGeom &f, const S &muL, const S &muR, bool boundary) const {
    return boundary ? muL : this->faceAverage.average(muL, muR, f.lambda);
  }
#define HOLDFAST_STRESS_FORWARD(S)                                                                           \
  S cellViscosity(const CellGeom &c, const S *U, const S *Q, const S &heavy, const StepContext &ctx)         \
      const override {                                                                                       \
    return self().template cellViscosityT<S>(c, U, Q, heavy, ctx);                                           \
  }                                                                                                          \
  S faceViscosity(const FaceGeom &f, const S &muL, const S &muR, bool boundary) const override {             \
    return self().template faceViscosityT<S>(f, muL, muR, boundary);                                         \
  }
  HOLDFAST_STRESS_FORWARD(double)
  HOLDFAST_STRESS_FORWARD(ADReal)
  HOLDFAST_STRESS_FORWARD(ADRealWide)
#undef HOLDFAST_STRESS_FORWARD
};

} // namespace holdfast
