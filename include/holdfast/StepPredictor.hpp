#pragma once
// The first Newton iterate of a time step, extrapolated from the last two accepted states:
//   U0(n+1) = U(n) + (dt(n) / dt(n-1)) (U(n) - U(n-1)),
// with the bounded fields clipped into their bounds. Started from the last state instead, Newton spends
// its first iteration on the change over the step that the extrapolation already has. It is SNES's
// initial-guess hook, so the monolithic and the SIMPLE driver start from the same iterate; the history is
// part of a checkpoint, so a restarted run repeats the uninterrupted one.
#include "holdfast/FieldSets.hpp"
#include <petscts.h>

namespace holdfast {

class StepPredictor {
public:
  StepPredictor() = default;
  StepPredictor(const StepPredictor &) = delete;
  StepPredictor &operator=(const StepPredictor &) = delete;
  ~StepPredictor();
  // Attaches the hook to ts's SNES; U is the initial state.
  PetscErrorCode setUp(TS ts, const FieldSets &bounds, Vec U);
  bool active() const { return ts_ != nullptr; }
  // After each accepted step: U the new state, dt the step that reached it [s].
  PetscErrorCode accept(Vec U, double dt);
  // The state before the last accepted one and the step from it [s]; null and 0 before the second state.
  Vec previous() const { return levels_ == 2 ? previous_ : nullptr; }
  double previousStep() const { return levels_ == 2 ? step_ : 0.0; }
  // A checkpoint's history: U the state, previous the one before it, reached by a step dt [s].
  PetscErrorCode restore(Vec U, Vec previous, double dt);

private:
  static PetscErrorCode InitialGuess(SNES, Vec X, void *ctx);
  TS ts_ = nullptr;
  const FieldSets *bounds_ = nullptr;
  Vec last_ = nullptr, previous_ = nullptr, work_ = nullptr;
  double step_ = 0; // from previous_ to last_ [s]
  int levels_ = 0;  // accepted states held
};

} // namespace holdfast
