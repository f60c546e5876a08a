#pragma once
// Variable-step BDF2 on PETSc's implicit Euler step (-holdfast_integrator bdf2). TS hands the residual
// Euler's rate (U - U(n)) / dt; with w = dt / dt(n-1) the second-order backward difference is
//   U' = a (U - U(n)) / dt - b (U(n) - U(n-1)) / dt,   a = (1 + 2w) / (1 + w),   b = w^2 / (1 + w),
// and dU'/dU = a / dt, so the Jacobian's shift is Euler's times a. The first step, with no U(n-1), is
// Euler's. Unlike PETSc's TSBDF, whose history is private, the levels are holdfast's StepHistory, which
// a checkpoint keeps: a restarted run repeats the uninterrupted one.
#include "holdfast/StepHistory.hpp"

namespace holdfast {

class SecondOrderBackward {
public:
  SecondOrderBackward() = default;
  SecondOrderBackward(const SecondOrderBackward &) = delete;
  SecondOrderBackward &operator=(const SecondOrderBackward &) = delete;
  ~SecondOrderBackward();
  // The history must be set up.
  PetscErrorCode setUp(const StepHistory &history);
  bool active() const { return history_ != nullptr; }
  // a, the factor of Euler's shift, for a step dt [s].
  double shiftFactor(double dt) const;
  // BDF2's rate for a step dt from Euler's, into a work vector valid until the next call.
  PetscErrorCode rate(double dt, Vec eulerRate, Vec *bdf2Rate);

private:
  const StepHistory *history_ = nullptr;
  Vec work_ = nullptr;
};

} // namespace holdfast
