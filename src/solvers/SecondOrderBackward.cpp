#include "holdfast/SecondOrderBackward.hpp"

namespace holdfast {

SecondOrderBackward::~SecondOrderBackward() {
  VecDestroy(&work_);
}

PetscErrorCode SecondOrderBackward::setUp(const StepHistory &history) {
  PetscCheck(history.active(), PetscObjectComm((PetscObject)history.last()), PETSC_ERR_ORDER,
             "BDF2 needs the step history set up first");
  history_ = &history;
  PetscCall(VecDuplicate(history.last(), &work_));
  return 0;
}

double SecondOrderBackward::shiftFactor(double dt) const {
  if (!history_ || !history_->previous()) return 1.0;
  const double w = dt / history_->previousStep();
  return (1 + 2 * w) / (1 + w);
}

PetscErrorCode SecondOrderBackward::rate(double dt, Vec eulerRate, Vec *bdf2Rate) {
  *bdf2Rate = eulerRate;
  Vec previous = history_ ? history_->previous() : nullptr;
  if (!previous) return 0;
  const double w = dt / history_->previousStep(), a = shiftFactor(dt), b = w * w / (1 + w);
  // a Euler's rate - (b / dt) (U(n) - U(n-1))
  PetscCall(VecAXPBYPCZ(work_, -b / dt, b / dt, 0.0, history_->last(), previous));
  PetscCall(VecAXPY(work_, a, eulerRate));
  *bdf2Rate = work_;
  return 0;
}

} // namespace holdfast
