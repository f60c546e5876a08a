#include "holdfast/StepPredictor.hpp"

namespace holdfast {

StepPredictor::~StepPredictor() {
  VecDestroy(&work_);
}

PetscErrorCode StepPredictor::setUp(TS ts, const FieldSets &bounds, const StepHistory &history) {
  PetscCheck(history.active(), PetscObjectComm((PetscObject)ts), PETSC_ERR_ORDER,
             "The step predictor needs the step history set up first");
  ts_ = ts;
  bounds_ = &bounds;
  history_ = &history;
  PetscCall(VecDuplicate(history.last(), &work_));
  SNES snes;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESSetComputeInitialGuess(snes, InitialGuess, this));
  return 0;
}

PetscErrorCode StepPredictor::InitialGuess(SNES, Vec X, void *ctx) {
  auto *p = static_cast<StepPredictor *>(ctx);
  Vec previous = p->history_->previous(), last = p->history_->last();
  if (!previous) return 0; // X is the last state
  PetscReal dt;
  PetscCall(TSGetTimeStep(p->ts_, &dt));
  const double r = dt / p->history_->previousStep();
  // X = last - Y with Y = r (previous - last), Y cut back where X would leave a field's bounds
  PetscCall(VecAXPBYPCZ(p->work_, r, -r, 0.0, previous, last));
  PetscBool changed;
  PetscCall(p->bounds_->boundStep(last, p->work_, &changed));
  PetscCall(VecWAXPY(X, -1.0, p->work_, last));
  return 0;
}

} // namespace holdfast
