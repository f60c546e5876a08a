#pragma once
// Incompressible Navier-Stokes for one fluid or a water/air mixture with a transported water
// fraction, optionally through rigid porous zones (thesis ch. 2, formulations F1-F3 of
// PorousMedium), or a rigid-perfectly-plastic soil in air (ch. 3). Unknowns per cell: velocity (dim),
// pressure, and the fields of the terms (the fraction, the displacement, ...).
//
// The flow is assembled from terms (FlowTerm): continuity with its Rhie-Chow flux, fraction transport,
// momentum with a stress model, porous resistance, ... MixtureFlow holds what they share: the layout,
// the materials (mixture, porous medium, stress model), the body force, the boundary conditions. It gives
// each face its cells' materials and boundary state and each cell its density and porous material, and
// calls the terms.
//
// Well-balanced gravity: pressure and gravity enter every equation only through the balanced face
// difference  delta_f = p_R - p_L - rho_f g.(x_R - x_L)  (rho_f the linear face density). The cell
// force (grad p - rho g) is its least-squares reconstruction and the Rhie-Chow flux damps its
// face-compact minus interpolated part. A fluid at rest in hydrostatic balance makes every delta_f
// zero, hence every residual exactly zero, whatever the density jump.
#include "holdfast/Mesh.hpp"
#include "holdfast/Physics.hpp"
#include "models/flow/BoundaryCondition.hpp"
#include "models/flow/FlowTerm.hpp"
#include "models/flow/BodyForce.hpp"
#include "models/flow/ManufacturedSolution.hpp"
#include "models/flow/MixtureProperties.hpp"
#include "models/flow/PressureLevel.hpp"
#include "models/flow/StressModel.hpp"
#include "models/flow/UpwindWeight.hpp"
#include "models/frame/RollingFrame.hpp"
#include "models/porous/PorousMedium.hpp"
#include <memory>
#include <petscsys.h>

namespace holdfast {

class MixtureFlow : public PhysicsT<MixtureFlow> {
public:
  // Size of the boundary-state buffers: the most unknowns this model holds (3D velocity, pressure,
  // fraction, solid velocity and displacement).
  static constexpr int kMaxComponents = 3 + 1 + 1 + 3 + 3;
  // Reads the -flow_*, -vof_*, -mms_*, -ic_* and -bc_<region>_* options.
  // What the fluid is: one phase; water and air; or a rigid-perfectly-plastic soil and air (thesis ch. 3).
  enum class Kind { SinglePhase, FreeSurface, Granular };
  static PetscErrorCode create(MPI_Comm comm, const Mesh &mesh, Kind kind, std::unique_ptr<Physics> *physics);

  const Layout &layout() const override { return layout_; }
  int numGradients() const override { return layout_.components + 1; }
  bool fluxReadsGradient(int q) const override {
    for (const auto &t : terms_)
      if (!t->faceReadsGradient(q)) return false;
    return true;
  }
  bool boundaryInGradient(int q, int region) const override {
    return q < layout_.components || bcs_[region].fixesPressure();
  }
  int pinnedComponent() const override { return level_.kind == PressureLevelKind::Pin ? ip_ : -1; }
  int gaugedComponent() const override { return level_.kind == PressureLevelKind::Boundary ? -1 : ip_; }
  // Initial state of a cell from the -ic_* options (or the manufactured solution at t = 0).
  void initialState(const CellGeom &cell, double *U) const override;
  bool exactSolution(const double *x, double t, double *U) const override;
  std::vector<Monitor> monitors() const override;
  std::vector<std::string> derivedFields() const override;
  void cellDerived(const CellGeom &cell, const double *U, const double *Q, double time,
                   double *out) const override;
  bool transportVelocity(const CellGeom &cell, const double *U, double *v) const override;
  void cellMonitors(const CellGeom &cell, const double *U, const double *Q, const double *G, double time,
                    double *values) const override;
  void initialGlobals(double *G) const override {
    for (const auto &t : terms_) t->initialGlobals(G);
  }
  void faceMonitors(const FaceGeom &f, const CellGeom &c, const double *U, const double *Q, const double *G,
                    const StepContext &ctx, double *values) const override;

  template <class S>
  void faceDifferencesT(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL, const S *UR,
                        const S *G, const StepContext &ctx, S *delta) const;
  template <class S>
  void boundaryDifferencesT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *G,
                            const StepContext &ctx, S *delta) const;
  template <class S>
  void interiorFluxT(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL, const S *UR,
                     const S *QL, const S *QR, const S *G, const StepContext &ctx, S *F) const;
  template <class S>
  void boundaryFluxT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,
                     const StepContext &ctx, S *F) const;
  template <class S>
  void cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *Q, const S *G, const S *Gdot,
                     const StepContext &ctx, S *R) const;
  template <class S>
  void cellGlobalResidualT(const CellGeom &c, const S *U, const S *G, const StepContext &ctx, S *RG) const;
  template <class S>
  void boundaryGlobalResidualT(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,
                               const StepContext &ctx, S *RG) const;
  template <class S> void globalResidualT(const S *G, const S *Gdot, const StepContext &ctx, S *RG) const;
  template <class S> void pinResidualT(const CellGeom &c, const S *U, const StepContext &ctx, S *R) const;

private:
  template <class S> S heavy(const S *U) const { return ic_ >= 0 ? U[ic_] : S(0.0); }
  PorousMaterial material(const CellGeom &c) const {
    return porous_.active() ? porous_.at(c) : PorousMaterial();
  }
  // A face as the terms see it, with its cells' materials; UR, QR, cr: the boundary state and the cell's
  // gradients and geometry on a boundary face.
  template <class S>
  FlowFace<S> face(const FaceGeom &f, const CellGeom &cl, const CellGeom &cr, const S *UL, const S *UR,
                   const S *QL, const S *QR, const S *G, const BoundaryCondition *bc,
                   const StepContext &ctx) const;
  // A boundary face with its boundary state UB and the face terms' flux F through it (F zeroed by the
  // caller).
  template <class S>
  FlowFace<S> boundaryFace(const FaceGeom &f, const CellGeom &c, const S *UP, const S *QP, const S *G,
                           const StepContext &ctx, S *UB, S *F) const;
  template <class S>
  void boundaryState(const FaceGeom &f, const CellGeom &c, const S *UP, const S *G, const StepContext &ctx,
                     S *UB) const;
  double surfaceAbove(const double *x) const; // height of the initial water's top above x, or -inf [m]
  double heapTop(const double *x) const {     // the heap's surface above x [m]
    return icHeap_[0] - icHeap_[1] * (x[0] - icHeap_[2]) * (x[0] - icHeap_[2]);
  }

  Layout layout_;
  int dim_ = 2, iv_ = 0, ip_ = 2, ic_ = -1; // offsets of the velocity, pressure and heavy fraction (-1: none)
  MixtureProperties mix_;
  UpwindWeight upwind_;
  PorousMedium porous_;
  std::unique_ptr<StressModel> stress_;
  std::string phase_ = "water"; // name of the heavy phase's field and monitors
  // The terms, in the order they publish face quantities: continuity, the fraction, the rest.
  std::vector<std::unique_ptr<FlowTerm>> terms_;
  std::vector<size_t> termDerived_; // how many derived fields each term writes
  // The terms with each kernel (FlowTerm::Kernel), in the same order.
  std::vector<const FlowTerm *> boundaryValueTerms_, faceTerms_, cellTerms_, cellGlobalTerms_,
      boundaryGlobalTerms_, globalTerms_;
  ManufacturedSolution mms_;
  BodyForce body_;
  PressureLevel level_;
  std::vector<BoundaryCondition> bcs_;
  // initial condition
  double icVelocity_[3] = {0, 0, 0};
  std::vector<double> icWaterBoxes_; // boxes of initial water, 2 dim numbers each [m]
  bool icHydrostatic_ = true;
  double floor_ = 0;           // lowest height along gravity, for the surge-front monitor [m]
  double icLevel_ = -1e300;    // heavy phase below this height (-ic_<phase>_level) [m]
  std::vector<double> icHeap_; // h_max, s, x_c of a heap (6.12), or empty
  // Cells with less of the heavy phase set no Courant step (-vof_courant_fraction_min) [-]
  double courantFractionMin_ = 0;
  // Monitors beyond the flow's own, for a hold (a rolling frame, or a soil with its displacement): their
  // places in monitors(), -1 when absent.
  struct HoldMonitors {
    int cog = -1, displacement = -1, strain = -1, plastic = -1, moment = -1, angle = -1;
    int displacementField = -1, plasticField = -1; // the displacement's and the plastic strain's offsets
    int strainTerm = -1, strainDerived = -1; // the term writing strain_norm, and its place among its fields
    std::vector<int> wall;                   // per boundary region: its normal-force monitor
  } mon_;
  void setMonitors();
  std::vector<Monitor> flowMonitors() const;    // energy, speed, the fraction's volumes and bounds, the front
  static constexpr size_t kMaxTermDerived = 16; // derived fields of one term, for the strain monitor
  std::vector<std::string> regions_;
  std::vector<int> boundaryRegion_; // per region: has boundary faces
  RollingFrameInfo roll_;           // the axis of the heeling moment, the roll angle
};

} // namespace holdfast

#include "models/flow/MixtureFlowKernels.hpp"
