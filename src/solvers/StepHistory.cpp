#include "holdfast/StepHistory.hpp"
#include <utility>

namespace holdfast {

StepHistory::~StepHistory() {
  VecDestroy(&last_);
  VecDestroy(&previous_);
}

PetscErrorCode StepHistory::setUp(Vec U) {
  if (active()) return 0;
  PetscCall(VecDuplicate(U, &last_));
  PetscCall(VecDuplicate(U, &previous_));
  PetscCall(VecCopy(U, last_));
  levels_ = 1;
  return 0;
}

PetscErrorCode StepHistory::accept(Vec U, double dt) {
  if (!active()) return 0;
  std::swap(last_, previous_);
  PetscCall(VecCopy(U, last_));
  step_ = dt;
  levels_ = 2;
  return 0;
}

PetscErrorCode StepHistory::restore(Vec U, Vec previous, double dt) {
  if (!active()) return 0;
  PetscCall(VecCopy(U, last_));
  levels_ = 1;
  if (previous && dt > 0) {
    PetscCall(VecCopy(previous, previous_));
    step_ = dt;
    levels_ = 2;
  }
  return 0;
}

} // namespace holdfast
