#include "holdfast/StepPredictor.hpp"
#include <utility>

namespace holdfast {

StepPredictor::~StepPredictor() {
  VecDestroy(&last_);
  VecDestroy(&previous_);
  VecDestroy(&work_);
}

PetscErrorCode StepPredictor::setUp(TS ts, const FieldSets &bounds, Vec U) {
  ts_ = ts;
  bounds_ = &bounds;
  PetscCall(VecDuplicate(U, &last_));
  PetscCall(VecDuplicate(U, &previous_));
  PetscCall(VecDuplicate(U, &work_));
  PetscCall(VecCopy(U, last_));
  levels_ = 1;
  SNES snes;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESSetComputeInitialGuess(snes, InitialGuess, this));
  return 0;
}

PetscErrorCode StepPredictor::accept(Vec U, double dt) {
  if (!active()) return 0;
  std::swap(last_, previous_);
  PetscCall(VecCopy(U, last_));
  step_ = dt;
  levels_ = 2;
  return 0;
}

PetscErrorCode StepPredictor::restore(Vec U, Vec previous, double dt) {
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

PetscErrorCode StepPredictor::InitialGuess(SNES, Vec X, void *ctx) {
  auto *p = static_cast<StepPredictor *>(ctx);
  if (p->levels_ < 2) return 0; // X is the last state
  PetscReal dt;
  PetscCall(TSGetTimeStep(p->ts_, &dt));
  const double r = dt / p->step_;
  // X = last - Y with Y = r (previous - last), Y cut back where X would leave a field's bounds
  PetscCall(VecAXPBYPCZ(p->work_, r, -r, 0.0, p->previous_, p->last_));
  PetscBool changed;
  PetscCall(p->bounds_->boundStep(p->last_, p->work_, &changed));
  PetscCall(VecWAXPY(X, -1.0, p->work_, p->last_));
  return 0;
}

} // namespace holdfast
