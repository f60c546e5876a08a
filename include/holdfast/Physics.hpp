#pragma once
// The interface between the core (mesh, assembly, solvers) and the physics in models/.
// A Physics owns the cell layout and evaluates the local kernels; the core loops over faces and
// cells, reconstructs gradients and differentiates. Every kernel exists once, as a template on the
// scalar type: PhysicsT forwards the double (residual) and ADReal (Jacobian) entry points to it.
#include "holdfast/AD.hpp"
#include "holdfast/Geometry.hpp"
#include "holdfast/Layout.hpp"
#include <string>
#include <vector>

namespace holdfast {

struct Monitor {
  enum Reduction { Sum, Max, Min };
  std::string name; // CSV column, with its unit, e.g. "water_volume_m3"
  Reduction reduction;
  bool boundary = false; // a sum over the boundary faces (faceMonitors), not over the cells
  int per = -1;          // a sum divided by the sum of monitor `per`: a mean (a centre of gravity)
};

struct StepContext {
  double time = 0;     // [s]
  double timeStep = 1; // current step size [s]
  // Fixed time scale for the operator (the transient Rhie-Chow coefficient) instead of the step, 0: the
  // step. IDA's error control needs F(t, U, Udot) independent of the step; the step itself then
  // enters only limiters and scalings (HRIC's Courant blend, the gauge row).
  double fixedOperatorStep = 0;
  double operatorStep() const { return fixedOperatorStep > 0 ? fixedOperatorStep : timeStep; }
  // Iteration of the nonlinear solve that evaluates this Jacobian (-1: unknown, or a residual), so that a
  // model may linearise by Picard in the first iterations and by Newton after them.
  int nonlinearIteration = -1;
  // The line search's step length of the update that led to this iterate (a Jacobian's; 1 elsewhere),
  // for a model that carries a linearisation's state from iterate to iterate.
  double stepLength = 1;
};

// Signatures shared by the scalar types; see MixtureFlow for what each one means. G holds the global
// unknowns (Layout::globals of them, the same on every rank): every kernel sees them, seeded for AD like
// the cells' unknowns, so that a body force of a global (the roll angle of a hull) reaches the balanced
// differences, the gradients and the fluxes; the cells see their rates Gdot too (an angular
// acceleration). cellGlobalResidual and boundaryGlobalResidual give a cell's and a boundary face's part
// of each global equation, which the assembler sums over the mesh (a cell's part reads its state and the
// globals; a boundary face's part its cell's state and gradients, as a boundary flux does, so that it may
// integrate the wall's traction), and globalResidual the part that is no sum (a hull's own equation of
// motion), added once.
#define HOLDFAST_PHYSICS_KERNELS(S, SPEC)                                                                    \
  virtual void faceDifferences(const FaceGeom &, const CellGeom &, const CellGeom &, const S *UL,            \
                               const S *UR, const S *G, const StepContext &, S *delta) const SPEC;           \
  virtual void boundaryDifferences(const FaceGeom &, const CellGeom &, const S *UP, const S *G,              \
                                   const StepContext &, S *delta) const SPEC;                                \
  virtual void interiorFlux(const FaceGeom &, const CellGeom &, const CellGeom &, const S *UL, const S *UR,  \
                            const S *QL, const S *QR, const S *G, const StepContext &, S *F) const SPEC;     \
  virtual void boundaryFlux(const FaceGeom &, const CellGeom &, const S *UP, const S *QP, const S *G,        \
                            const StepContext &, S *F) const SPEC;                                           \
  virtual void cellResidual(const CellGeom &, const S *U, const S *Udot, const S *Q, const S *G,             \
                            const S *Gdot, const StepContext &, S *R) const SPEC;                            \
  virtual void cellGlobalResidual(const CellGeom &, const S *U, const S *G, const StepContext &, S *RG)      \
      const SPEC;                                                                                            \
  virtual void boundaryGlobalResidual(const FaceGeom &, const CellGeom &, const S *UP, const S *QP,          \
                                      const S *G, const StepContext &, S *RG) const SPEC;                    \
  virtual void globalResidual(const S *G, const S *Gdot, const StepContext &, S *RG) const SPEC;             \
  virtual void pinResidual(const CellGeom &, const S *U, const StepContext &, S *R) const SPEC;

class Physics {
public:
  virtual ~Physics() = default;
  virtual const Layout &layout() const = 0;
  // Quantities whose cell gradients are reconstructed (least squares over face differences).
  virtual int numGradients() const = 0;
  // Do the face fluxes read the gradient of quantity q? The Jacobian of a face is taken with respect to
  // those only; a wrong false makes it inexact (the Jacobian tests would see it).
  virtual bool fluxReadsGradient(int) const { return true; }
  // Does boundary region `region` take part in the reconstruction of quantity q?
  virtual bool boundaryInGradient(int q, int region) const = 0;
  // Component whose equation is replaced by a gauge condition in one cell (-1: none).
  virtual int pinnedComponent() const { return -1; }
  // Component whose level is a gauge (pinned, or fixed by a mean condition), -1 when boundaries fix it:
  // errors against an exact solution remove its mean difference.
  virtual int gaugedComponent() const { return pinnedComponent(); }
  // Initial state of a cell, and of the global unknowns (zero unless the physics says otherwise).
  virtual void initialState(const CellGeom &cell, double *U) const = 0;
  virtual void initialGlobals(double *) const {}
  // Exact solution at x, t when the scene has one (verification); false otherwise.
  virtual bool exactSolution(const double *, double, double *) const { return false; }
  // The velocity that carries material through a cell (the pore velocity in a porous medium), from
  // which the adaptive step measures its Courant number; false: the physics transports nothing.
  virtual bool transportVelocity(const CellGeom &, const double * /*U*/, double * /*v*/) const {
    return false;
  }
  // Scalars monitored every step (CSV columns): a value per cell from its state and gradients, reduced
  // over the mesh, or (Monitor::boundary) a value per boundary face, summed, such as the force on a wall.
  // Each writes the entries of its own monitors.
  virtual std::vector<Monitor> monitors() const { return {}; }
  virtual void cellMonitors(const CellGeom &, const double * /*U*/, const double * /*Q*/,
                            const double * /*G*/, double /*time*/, double *) const {}
  virtual void faceMonitors(const FaceGeom &, const CellGeom &, const double * /*U*/, const double * /*Q*/,
                            const double * /*G*/, const StepContext &, double *) const {}
  // Derived cell quantities written with each snapshot (e.g. strains), computed from a cell's state and
  // its reconstructed gradients Q at a time; names are CSV columns.
  virtual std::vector<std::string> derivedFields() const { return {}; }
  virtual void cellDerived(const CellGeom &, const double *, const double *, double, double *) const {}

  HOLDFAST_PHYSICS_KERNELS(double, = 0)
  HOLDFAST_PHYSICS_KERNELS(ADReal, = 0)
  HOLDFAST_PHYSICS_KERNELS(ADRealNarrow, = 0)
  HOLDFAST_PHYSICS_KERNELS(ADRealWide, = 0)
};

// CRTP adapter: Derived implements each kernel once as `template <class S> void name(...)`.
template <class Derived> class PhysicsT : public Physics {
  const Derived &self() const { return static_cast<const Derived &>(*this); }

public:
  // Defaults a physics without global unknowns or a gauge row does not write (Derived's own hide them).
  template <class S>
  void cellGlobalResidualT(const CellGeom &, const S *, const S *, const StepContext &, S *) const {}
  template <class S>
  void boundaryGlobalResidualT(const FaceGeom &, const CellGeom &, const S *, const S *, const S *,
                               const StepContext &, S *) const {}
  template <class S> void globalResidualT(const S *, const S *, const StepContext &, S *) const {}
  template <class S> void pinResidualT(const CellGeom &, const S *, const StepContext &, S *) const {}

#define HOLDFAST_FORWARD(S)                                                                                  \
  void faceDifferences(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL, const S *UR,  \
                       const S *G, const StepContext &ctx, S *delta) const override {                        \
    self().template faceDifferencesT<S>(f, cl, cr, UL, UR, G, ctx, delta);                                   \
  }                                                                                                          \
  void boundaryDifferences(const FaceGeom &f, const CellGeom &c, const S *UP, const S *G,                    \
                           const StepContext &ctx, S *delta) const override {                                \
    self().template boundaryDifferencesT<S>(f, c, UP, G, ctx, delta);                                        \
  }                                                                                                          \
  void interiorFlux(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL, const S *UR,     \
                    const S *QL, const S *QR, const S *G, const StepContext &ctx, S *F) const override {     \
    self().template interiorFluxT<S>(f, cl, cr, UL, UR, QL, QR, G, ctx, F);                                  \
  }                                                                                                          \
  void boundaryFlux(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,              \
                    const StepContext &ctx, S *F) const override {                                           \
    self().template boundaryFluxT<S>(f, c, UP, QP, G, ctx, F);                                               \
  }                                                                                                          \
  void cellResidual(const CellGeom &c, const S *U, const S *Udot, const S *Q, const S *G, const S *Gdot,     \
                    const StepContext &ctx, S *R) const override {                                           \
    self().template cellResidualT<S>(c, U, Udot, Q, G, Gdot, ctx, R);                                        \
  }                                                                                                          \
  void cellGlobalResidual(const CellGeom &c, const S *U, const S *G, const StepContext &ctx, S *RG)          \
      const override {                                                                                       \
    self().template cellGlobalResidualT<S>(c, U, G, ctx, RG);                                                \
  }                                                                                                          \
  void boundaryGlobalResidual(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,    \
                              const StepContext &ctx, S *RG) const override {                                \
    self().template boundaryGlobalResidualT<S>(f, c, UP, QP, G, ctx, RG);                                    \
  }                                                                                                          \
  void globalResidual(const S *G, const S *Gdot, const StepContext &ctx, S *RG) const override {             \
    self().template globalResidualT<S>(G, Gdot, ctx, RG);                                                    \
  }                                                                                                          \
  void pinResidual(const CellGeom &c, const S *U, const StepContext &ctx, S *R) const override {             \
    self().template pinResidualT<S>(c, U, ctx, R);                                                           \
  }
  HOLDFAST_FORWARD(double)
  HOLDFAST_FORWARD(ADReal)
  HOLDFAST_FORWARD(ADRealNarrow)
  HOLDFAST_FORWARD(ADRealWide)
#undef HOLDFAST_FORWARD
};

} // namespace holdfast
