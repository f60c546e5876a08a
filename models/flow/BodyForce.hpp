#pragma once
// The body force of the flow as the gradient of a potential, b = -grad Phi, so that it enters every
// equation where the pressure does: in the balanced face difference p_R - p_L + rho_f (Phi_R - Phi_L).
// Phi is uniform gravity in any direction (GravityPotential), plus, in a scene that has one, the potential
// of a moving frame (BodyPotential): a function of position, time and the global unknowns, such as a
// hold's gravity turned by the roll angle and the centrifugal part of thesis ch. 6. A frame's
// non-conservative parts (Euler, Coriolis) are cell forces of a FlowTerm, not part of Phi.
#include "holdfast/AD.hpp"
#include "holdfast/Physics.hpp"
#include "models/flow/GravityPotential.hpp"
#include <memory>

namespace holdfast {

#define HOLDFAST_POTENTIAL_KERNELS(S, SPEC)                                                                  \
  virtual S difference(const double *x, const double *d, const S *G, const StepContext &) const SPEC;

// Phi(x + d) - Phi(x) [m^2/s^2] of a frame, written once as a template (BodyPotentialT forwards).
class BodyPotential {
public:
  virtual ~BodyPotential() = default;
  HOLDFAST_POTENTIAL_KERNELS(double, = 0)
  HOLDFAST_POTENTIAL_KERNELS(ADReal, = 0)
  HOLDFAST_POTENTIAL_KERNELS(ADRealNarrow, = 0)
  HOLDFAST_POTENTIAL_KERNELS(ADRealWide, = 0)
};

template <class Derived> class BodyPotentialT : public BodyPotential {
  const Derived &self() const { return static_cast<const Derived &>(*this); }

public:
#define HOLDFAST_POTENTIAL_FORWARD(S)                                                                        \
  S difference(const double *x, const double *d, const S *G, const StepContext &ctx) const override {        \
    return self().template differenceT<S>(x, d, G, ctx);                                                     \
  }
  HOLDFAST_POTENTIAL_FORWARD(double)
  HOLDFAST_POTENTIAL_FORWARD(ADReal)
  HOLDFAST_POTENTIAL_FORWARD(ADRealNarrow)
  HOLDFAST_POTENTIAL_FORWARD(ADRealWide)
#undef HOLDFAST_POTENTIAL_FORWARD
};

struct BodyForce {
  GravityPotential gravity;             // -flow_gravity
  std::unique_ptr<BodyPotential> frame; // a moving frame's potential, or none

  // rho (Phi(x + d) - Phi(x)): the weight of a column of density rho over d, from x [Pa]
  template <class S>
  S weight(const S &rho, const double *x, const double *d, const S *G, const StepContext &ctx) const {
    S w = rho * gravity.difference(d);
    if (frame) w += rho * frame->difference(x, d, G, ctx);
    return w;
  }
};

} // namespace holdfast
