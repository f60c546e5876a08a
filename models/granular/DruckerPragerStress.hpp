#pragma once
// The rigid-perfectly-plastic soil of thesis ch. 3 as a stress model: the mixture rule with the soil's
// apparent viscosity from its cell's pressure and velocity gradient (GranularRheology). In the first
// -granular_picard_iterations of a solve the Jacobian takes that viscosity as a constant (Picard).
// Snapshots add the plastic strain rate lambda_dot (3.19) and the viscosity.
#include "holdfast/Layout.hpp"
#include "models/flow/MixtureProperties.hpp"
#include "models/flow/StressModel.hpp"
#include "models/granular/GranularRheology.hpp"
#include <algorithm>
#include <memory>

namespace holdfast {

class DruckerPragerStress : public StressModelT<DruckerPragerStress> {
public:
  // Reads the -granular_* rheology options; the velocity, pressure and fraction from the layout.
  static PetscErrorCode create(MPI_Comm comm, const Layout &layout, const MixtureProperties *mix,
                               std::unique_ptr<StressModel> *model);

  template <class S>
  S cellViscosityT(const CellGeom &, const S *U, const S *Q, const S &heavy, const StepContext &ctx) const {
    return viscosity(U[ip_], &Q[iv_ * dim_], heavy, ctx);
  }
  // Inside the soil (both cells' soil fraction above kSoilInside), the soil's viscosity at the face's own
  // pressure and strain rate; at and beside the soil/air interface the harmonic mean of the cells': there
  // the face's strain rate is the air's, and the closure evaluated with it made Newton stall
  // (docs/bingham.md).
  template <class S> S faceStateViscosityT(const FlowFace<S> &face) const {
    if (face.boundary) {
      if (value(face.UL[ic_]) < kSoilInside) return face.muL;
      const FaceState<S> s(face, dim_, iv_, ip_);
      return mix_->mu(face.UL[ic_], soilViscosity(s.pressure, s.grad, face.ctx));
    }
    if (std::min(value(face.UL[ic_]), value(face.UR[ic_])) < kSoilInside)
      return FaceViscosity{FaceViscosityKind::Harmonic}.average(face.muL, face.muR, face.f.lambda);
    const FaceState<S> s(face, dim_, iv_, ip_);
    const S soil = soilViscosity(s.pressure, s.grad, face.ctx);
    return FaceViscosity{FaceViscosityKind::Harmonic}.average(mix_->mu(face.UL[ic_], soil),
                                                              mix_->mu(face.UR[ic_], soil), face.f.lambda);
  }
  std::vector<std::string> derivedFields() const override { return {"strain_rate", "viscosity"}; }
  void cellDerived(const CellGeom &c, const double *U, const double *Q, double time,
                   double *out) const override {
    StepContext ctx;
    ctx.time = time;
    out[0] = rheology_.strainRate(&Q[iv_ * dim_], dim_);
    out[1] = cellViscosityT<double>(c, U, Q, U[ic_], ctx);
  }

private:
  static constexpr double kSoilInside = 0.99;
  // The soil's viscosity at pressure p and velocity gradient gradV (a constant in a Picard iteration).
  template <class S> S soilViscosity(const S &p, const S *gradV, const StepContext &ctx) const {
    if (ctx.nonlinearIteration < 0 || ctx.nonlinearIteration >= rheology_.picardIterations)
      return rheology_.viscosity(p, gradV, dim_, ctx.time);
    double grad[9];
    for (int k = 0; k < dim_ * dim_; ++k) grad[k] = value(gradV[k]);
    return S(rheology_.viscosity(value(p), grad, dim_, ctx.time));
  }
  template <class S> S viscosity(const S &p, const S *gradV, const S &heavy, const StepContext &ctx) const {
    return mix_->mu(heavy, soilViscosity(p, gradV, ctx));
  }

  GranularRheology rheology_;
  const MixtureProperties *mix_ = nullptr; // the flow's, which outlives the model
  int dim_ = 2, iv_ = 0, ip_ = 0, ic_ = 0; // offsets of the velocity, pressure and soil fraction
};

} // namespace holdfast
