#pragma once
// The first Newton iterate of a time step, extrapolated from the last two accepted states:
//   U0(n+1) = U(n) + (dt(n) / dt(n-1)) (U(n) - U(n-1)),
// with the bounded fields clipped into their bounds. Started from the last state instead, Newton spends
// its first iteration on the change over the step that the extrapolation already has. It is SNES's
// initial-guess hook, so the monolithic and the SIMPLE driver start from the same iterate.
#include "holdfast/FieldSets.hpp"
#include "holdfast/StepHistory.hpp"
#include <petscts.h>

namespace holdfast {

class StepPredictor {
public:
  StepPredictor() = default;
  StepPredictor(const StepPredictor &) = delete;
  StepPredictor &operator=(const StepPredictor &) = delete;
  ~StepPredictor();
  // Attaches the hook to ts's SNES; the history must be set up.
  PetscErrorCode setUp(TS ts, const FieldSets &bounds, const StepHistory &history);

private:
  static PetscErrorCode InitialGuess(SNES, Vec X, void *ctx);
  TS ts_ = nullptr;
  const FieldSets *bounds_ = nullptr;
  const StepHistory *history_ = nullptr;
  Vec work_ = nullptr;
};

} // namespace holdfast
