#pragma once
// A solve's residual norms by iteration, and whether the last has not halved over a window of iterations:
// the stall tests of Newton (DivergenceTest) and of the Krylov solves (LinearStallTest). The norms are kept
// by iteration number, since restarted GMRES tests the same iteration at the end of a cycle and the start
// of the next.
#include <petscsys.h>
#include <vector>

namespace holdfast {

class StallWindow {
public:
  explicit StallWindow(PetscInt window = 0) : window_(window) {}
  void setWindow(PetscInt window) { window_ = window; }
  PetscInt window() const { return window_; }
  // Records the norm of iteration it (0 begins a solve).
  void record(PetscInt it, PetscReal norm) {
    norms_.resize((size_t)it + 1);
    norms_[it] = norm;
  }
  PetscReal first() const { return norms_.front(); }
  // After record(it, norm): is norm not half of the norm `window` iterations before (once the window is set
  // and has passed)? PetscInfo on the solver says so.
  PetscErrorCode stalled(PetscObject solver, PetscInt it, bool *yes) const {
    *yes = false;
    if (window_ <= 0 || it < window_) return 0;
    const PetscReal before = norms_[it - window_];
    if (norms_[it] <= 0.5 * before) return 0;
    *yes = true;
    PetscCall(PetscInfo(solver,
                        "Stalled: residual norm %g not half of %g, %" PetscInt_FMT " iterations ago\n",
                        (double)norms_[it], (double)before, window_));
    return 0;
  }

private:
  PetscInt window_;
  std::vector<PetscReal> norms_;
};

} // namespace holdfast
