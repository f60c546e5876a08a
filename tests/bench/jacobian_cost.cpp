// The cost of a Jacobian in residual evaluations (issue 13's target: at most 8), measured on a scene's own
// state: runs the scene given by the command-line options (a few steps, -holdfast_steps_max), then times
// the residual and the AD Jacobian -bench_repeats times each at the last state and reports the fastest of
// each, in CPU time, which on a virtual machine leaves out the time the host gives to others (steal). A
// benchmark, not a test.
//   build/tests/jacobian_cost -options_file cases/column-collapse/scene.opts -dm_plex_box_faces 112,28
//       -holdfast_steps_max 20 -holdfast_quiet -bench_repeats 20
#include "holdfast/Simulation.hpp"
#include <algorithm>
#include <ctime>

using namespace holdfast;

namespace {
double CpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

PetscErrorCode Measure() {
  PetscInt repeats = 20;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Jacobian cost", "holdfast");
  PetscCall(PetscOptionsInt("-bench_repeats", "Evaluations of each kind; the fastest counts", NULL, repeats,
                            &repeats, NULL));
  PetscOptionsEnd();
  PetscCheck(repeats > 0, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-bench_repeats must be positive");
  Simulation sim;
  PetscCall(sim.setUp(PETSC_COMM_WORLD));
  PetscCall(sim.run());
  Vec U = sim.solution(), Udot, F;
  PetscCall(VecDuplicate(U, &Udot));
  PetscCall(VecDuplicate(U, &F));
  PetscCall(VecSet(Udot, 0.0));
  Mat J;
  PetscCall(sim.assembler().createMatrix(&J));
  PetscReal t, dt;
  PetscCall(TSGetTime(sim.ts(), &t));
  PetscCall(TSGetTimeStep(sim.ts(), &dt));
  double residual = 1e300, jacobian = 1e300;
  for (PetscInt r = 0; r < repeats; ++r) {
    PetscCall(PetscBarrier(NULL));
    const double t0 = CpuSeconds();
    PetscCall(sim.evaluateResidual(t, dt, U, Udot, F));
    const double t1 = CpuSeconds();
    PetscCall(sim.evaluateJacobian(t, dt, 1.0 / dt, U, Udot, J, J));
    const double t2 = CpuSeconds();
    residual = std::min(residual, t1 - t0);
    jacobian = std::min(jacobian, t2 - t1);
  }
  PetscInt cells;
  PetscCall(VecGetSize(U, &cells));
  PetscCall(
      PetscPrintf(PETSC_COMM_WORLD,
                  "jacobian_cost: residual %.4g ms, Jacobian %.4g ms, ratio %.2f residuals (fastest of %d "
                  "each, %d unknowns)\n",
                  1e3 * residual, 1e3 * jacobian, jacobian / residual, (int)repeats, (int)cells));
  PetscCall(MatDestroy(&J));
  PetscCall(VecDestroy(&Udot));
  PetscCall(VecDestroy(&F));
  return 0;
}
} // namespace

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(Measure());
  PetscCall(PetscFinalize());
  return 0;
}
