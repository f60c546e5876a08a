#pragma once
// The last two accepted states and the step between them. The step predictor extrapolates from them,
// holdfast's BDF2 differences them, and a checkpoint keeps them, so that a restarted run takes the same
// steps as the uninterrupted one.
#include <petscvec.h>

namespace holdfast {

class StepHistory {
public:
  StepHistory() = default;
  StepHistory(const StepHistory &) = delete;
  StepHistory &operator=(const StepHistory &) = delete;
  ~StepHistory();
  // U is the initial state. Called once, by whoever needs the history first.
  PetscErrorCode setUp(Vec U);
  bool active() const { return last_ != nullptr; }
  // After each accepted step: U the new state, dt the step that reached it [s].
  PetscErrorCode accept(Vec U, double dt);
  // A checkpoint's history: U the state, previous the one before it (or null), reached by a step dt [s].
  PetscErrorCode restore(Vec U, Vec previous, double dt);
  Vec last() const { return last_; }
  // The state before the last accepted one and the step from it [s]; null and 0 before the second state.
  Vec previous() const { return levels_ == 2 ? previous_ : nullptr; }
  double previousStep() const { return levels_ == 2 ? step_ : 0.0; }

private:
  Vec last_ = nullptr, previous_ = nullptr;
  double step_ = 0; // from previous_ to last_ [s]
  int levels_ = 0;  // accepted states held
};

} // namespace holdfast
