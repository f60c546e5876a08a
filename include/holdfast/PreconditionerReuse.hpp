#pragma once
// A preconditioner kept across Newton iterations and time steps for as long as it works
// (-holdfast_pc_reuse_its N). Where the preconditioner is an LU, its factorisation costs several Krylov
// iterations on the old factors, and the Jacobian changes little from one iterate, or one step, to the
// next. So the factors are rebuilt only when a Krylov solve on them needs N iterations: that solve stops
// there and Newton takes its direction as it stands (an inexact Newton step), and the next Jacobian is
// factored afresh. A retried time step starts from fresh factors too. PETSc's -snes_lag_preconditioner
// rebuilds at a fixed count instead, which at the yield onset of a granular start is far too seldom and
// later far too often.
#include <petscsnes.h>

namespace holdfast {

class PreconditionerReuse {
public:
  // Wraps the convergence test of snes's KSP; call after SNESSetFromOptions. maxIterations 0 leaves
  // SNES's own lag.
  PetscErrorCode setUp(SNES snes, PetscInt maxIterations);
  bool active() const { return maxIterations_ > 0; }
  // Before the Jacobian of Newton iteration `iteration` of a solve: rebuild the preconditioner from it, or
  // keep the one there is.
  PetscErrorCode beforeJacobian(SNES snes, PetscInt iteration);
  // The time step of the last solve was accepted (its next solve is no retry).
  void stepAccepted() { retry_ = false; }
  PetscInt builds() const { return builds_; }

private:
  static PetscErrorCode Converged(KSP, PetscInt, PetscReal, KSPConvergedReason *, void *);
  static PetscErrorCode Destroy(void *);
  PetscInt maxIterations_ = 0;
  bool stale_ = false;  // the KSP's preconditioner was built from an earlier Jacobian
  bool rebuild_ = true; // build it from the next Jacobian
  bool retry_ = false;  // a solve has begun and its step has not been accepted yet
  PetscInt builds_ = 0; // preconditioners built so far
  PetscErrorCode (*test_)(KSP, PetscInt, PetscReal, KSPConvergedReason *, void *) = nullptr;
  void *testContext_ = nullptr;
  PetscErrorCode (*testDestroy_)(void *) = nullptr;
};

} // namespace holdfast
