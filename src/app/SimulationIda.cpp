// SUNDIALS IDA (variable-order, variable-step BDF with local error control) as the time integrator
// of the same residual F(t, U, Udot) = 0. The nonlinear solve of each step is still PETSc SNES with
// the scene's fieldsplit preconditioner (SUNNonlinSol_PetscSNES); the Jacobian dF/dU + cj dF/dUdot is
// the AD Jacobian. Pressure is algebraic and excluded from the error test.
#include "holdfast/LinearStallTest.hpp"
#include "holdfast/Simulation.hpp"
#include <cmath>
#include <cstdlib>
#include <string>
#include <ida/ida.h>
#include <nvector/nvector_petsc.h>
#include <sunnonlinsol/sunnonlinsol_petscsnes.h>

namespace holdfast {

namespace {

struct IdaContext {
  Simulation *sim;
  PetscErrorCode (*projector)(SNESLineSearch, Vec, Vec, PetscBool *, void *);
  void *mem = nullptr;
  Vec y = nullptr, yp = nullptr; // work: the current iterate and its derivative
};

// The step IDA is attempting (its first call precedes any step).
double CurrentStep(void *mem, double fallback) {
  realtype h = 0;
  IDAGetCurrentStep(mem, &h);
  return h > 0 ? h : fallback;
}

int Residual(realtype t, N_Vector y, N_Vector yp, N_Vector F, void *user) {
  auto *c = static_cast<IdaContext *>(user);
  if (c->sim->evaluateResidual(t, CurrentStep(c->mem, c->sim->options().timeStep), N_VGetVector_Petsc(y),
                               N_VGetVector_Petsc(yp), N_VGetVector_Petsc(F), c->sim->options().timeStep))
    return -1;
  return 0; // a NaN stays in F: SNES stops with DIVERGED_FNORM_NAN and IDA retries a smaller step
}

// SNES solves for the correction ycor: the iterate is y = ypred + ycor, y' = yppred + cj ycor (into
// c->y and c->yp).
PetscErrorCode Iterate(IdaContext *c, Vec ycor, realtype *t, realtype *cj) {
  N_Vector ypred, yppred, yn, ypn, res;
  void *data;
  PetscCheck(IDAGetNonlinearSystemData(c->mem, t, &ypred, &yppred, &yn, &ypn, &res, cj, &data) == IDA_SUCCESS,
             PETSC_COMM_SELF, PETSC_ERR_LIB, "IDAGetNonlinearSystemData failed");
  PetscCall(VecWAXPY(c->y, 1.0, ycor, N_VGetVector_Petsc(ypred)));
  PetscCall(VecWAXPY(c->yp, *cj, ycor, N_VGetVector_Petsc(yppred)));
  return 0;
}

// The line-search pre-check of the TS path, on the iterate rather than the correction.
PetscErrorCode ProjectStateIntoBounds(SNESLineSearch ls, Vec ycor, Vec Y, PetscBool *changed, void *user) {
  auto *c = static_cast<IdaContext *>(user);
  realtype t, cj;
  PetscCall(Iterate(c, ycor, &t, &cj));
  PetscCall(c->projector(ls, c->y, Y, changed, c->sim));
  return 0;
}

PetscErrorCode Jacobian(SNES snes, Vec ycor, Mat A, Mat B, void *user) {
  auto *c = static_cast<IdaContext *>(user);
  realtype t, cj;
  PetscInt it; // so that a model's Picard warm-up (-granular_picard_iterations) applies under IDA too
  PetscCall(SNESGetIterationNumber(snes, &it));
  PetscCall(Iterate(c, ycor, &t, &cj));
  PetscCall(c->sim->evaluateJacobian(t, CurrentStep(c->mem, 1.0 / cj), cj, c->y, c->yp, A, B,
                                     c->sim->options().timeStep, (int)it));
  return 0;
}

} // namespace

PetscErrorCode Simulation::runIda() {
  PetscCheck(!simple_, comm_, PETSC_ERR_SUP, "-holdfast_integrator ida runs the monolithic driver only");
  SUNContext sun;
  MPI_Comm comm = comm_;
  PetscCheck(SUNContext_Create(&comm, &sun) == 0, comm_, PETSC_ERR_LIB, "SUNContext_Create failed");
  IdaContext c{this, ProjectIntoBounds};
  Vec Udot, id;
  PetscCall(VecDuplicate(U_, &Udot));
  PetscCall(VecDuplicate(U_, &id));
  PetscCall(VecDuplicate(U_, &c.y));
  PetscCall(VecDuplicate(U_, &c.yp));
  // IDA's error test needs a consistent Udot(0) (a column at rest accelerates at once); take it, and
  // the algebraic pressure, from one implicit Euler step of 1e-3 -holdfast_dt. A restart starts IDA
  // again in the same way from the checkpoint's state and time, with the checkpoint's next step as its
  // first: IDA's order and step history are not kept, so the restarted run agrees with the uninterrupted
  // one to IDA's tolerances, not bitwise.
  PetscReal start, firstStep;
  PetscInt step0;
  PetscCall(TSGetTime(ts_, &start));
  PetscCall(TSGetTimeStep(ts_, &firstStep));
  PetscCall(TSGetStepNumber(ts_, &step0));
  const double t0 = start + 1e-3 * opt_.timeStep;
  PetscCall(VecCopy(U_, Udot));
  PetscCall(TSMonitorCancel(ts_));
  PetscCall(TSSetPostStep(ts_, NULL));
  PetscCall(TSSetType(ts_, TSBEULER));
  PetscCall(TSSetTimeStep(ts_, t0 - start));
  PetscCall(TSSetMaxTime(ts_, t0));
  operatorStep_ = opt_.timeStep; // the operator IDA integrates
  PetscCall(TSSolve(ts_, U_));
  TSConvergedReason reason;
  PetscCall(TSGetConvergedReason(ts_, &reason));
  PetscCheck(reason > 0, comm_, PETSC_ERR_NOT_CONVERGED, "The implicit Euler start step of IDA failed");
  PetscCall(VecAYPX(Udot, -1.0, U_)); // U(t0) - U(start)
  PetscCall(VecScale(Udot, 1.0 / (t0 - start)));
  // Differential (1) and algebraic (0) fields: the pressure and an elliptic field have no time derivative.
  PetscCall(VecSet(id, 1.0));
  for (size_t f = 0; f < physics_->layout().fields.size(); ++f)
    if (!physics_->layout().fields[f].differential) PetscCall(fieldSets_.set(id, (int)f, 0.0));
  PetscCall(VecPointwiseMult(Udot, Udot, id)); // algebraic components have no derivative
  N_Vector y = N_VMake_Petsc(U_, sun), yp = N_VMake_Petsc(Udot, sun), nid = N_VMake_Petsc(id, sun);
  c.mem = IDACreate(sun);
  PetscCheck(c.mem && IDAInit(c.mem, Residual, t0, y, yp) == IDA_SUCCESS, comm_, PETSC_ERR_LIB,
             "IDAInit failed");
  IDASetUserData(c.mem, &c);
  IDASStolerances(c.mem, opt_.idaRtol, opt_.idaAtol);
  IDASetId(c.mem, nid);
  IDASetSuppressAlg(c.mem, SUNTRUE);
  IDASetStopTime(c.mem, opt_.timeEnd);
  IDASetInitStep(c.mem, firstStep);
  if (opt_.timeStepMax > 0) IDASetMaxStep(c.mem, opt_.timeStepMax);
  IDASetMaxNumSteps(c.mem, -1);
  SNES snes;
  PetscCall(SNESCreate(comm_, &snes));
  // The named fields for PCFIELDSPLIT. The DM's SNES callbacks are now IDA's: the TS is not used again.
  PetscCall(SNESSetDM(snes, mesh_.dm));
  PetscCall(SNESSetJacobian(snes, J_, P_ ? P_ : J_, Jacobian, &c));
  PetscCall(SNESSetFromOptions(snes));
  PetscCall(attachCompactSchur(snes));
  {
    KSP ksp;
    PetscCall(SNESGetKSP(snes, &ksp));
    PetscCall(AddLinearStallTest(ksp, linearStall_));
  }
  if (physics_->layout().anyBounded()) {
    SNESLineSearch ls;
    PetscCall(SNESGetLineSearch(snes, &ls));
    PetscCall(SNESLineSearchSetPreCheck(ls, ProjectStateIntoBounds, &c));
  }
  SUNNonlinearSolver nls = SUNNonlinSol_PetscSNES(y, snes, sun);
  PetscCheck(nls && IDASetNonlinearSolver(c.mem, nls) == IDA_SUCCESS, comm_, PETSC_ERR_LIB,
             "IDASetNonlinearSolver failed");
  KSP ksp;
  PetscCall(SNESGetKSP(snes, &ksp));

  // A restart's first row is the checkpoint's, in series.csv already: record() reopens the series there.
  PetscCall(record(step0, t0, t0 - start, 0, 0, 0, false, U_));
  realtype t = t0;
  int flag = IDA_SUCCESS;
  for (PetscInt step = step0 + 1; t < opt_.timeEnd * (1 - 1e-12) && step <= opt_.maxSteps; ++step) {
    flag = IDASolve(c.mem, opt_.timeEnd, &t, y, yp, IDA_ONE_STEP);
    if (flag < 0) break;
    long nni, etf, ncf;
    realtype h, next;
    PetscInt krylov;
    IDAGetNumNonlinSolvIters(c.mem, &nni);
    IDAGetNumErrTestFails(c.mem, &etf);
    IDAGetNumNonlinSolvConvFails(c.mem, &ncf);
    IDAGetLastStep(c.mem, &h);
    IDAGetCurrentStep(c.mem, &next);
    PetscCall(TSSetTimeStep(ts_, next)); // the step a checkpoint records as the next
    PetscCall(KSPGetTotalIterations(ksp, &krylov));
    const bool last = flag == IDA_TSTOP_RETURN || step == opt_.maxSteps;
    if (!last) PetscCall(pollStopSignal());
    PetscCall(record(step, t, h, (PetscInt)nni, krylov, (PetscInt)(etf + ncf), last || stopSignal_, U_));
    if (stopSignal_) break;
  }
  if (flag < 0) {
    long etf = 0, ncf = 0, nre = 0;
    IDAGetNumErrTestFails(c.mem, &etf);
    IDAGetNumNonlinSolvConvFails(c.mem, &ncf);
    IDAGetNumResEvals(c.mem, &nre);
    PetscCall(PetscPrintf(comm_, "IDA: %ld error-test failures, %ld nonlinear failures, %ld residuals\n", etf,
                          ncf, nre));
    PetscCall(writeSnapshot(U_, t)); // the last step IDA accepted
  }
  IDAFree(&c.mem);
  SUNNonlinSolFree(nls);
  N_VDestroy(y);
  N_VDestroy(yp);
  N_VDestroy(nid);
  SUNContext_Free(&sun);
  PetscCall(SNESDestroy(&snes));
  for (Vec *v : {&Udot, &id, &c.y, &c.yp}) PetscCall(VecDestroy(v));
  char *name = IDAGetReturnFlagName(flag); // allocated by SUNDIALS
  const std::string why = name;
  free(name);
  PetscCheck(flag >= 0, comm_, PETSC_ERR_NOT_CONVERGED,
             "IDA failed at t = %g s: %s (output written so far is kept in %s)", (double)t, why.c_str(),
             opt_.outputDir.c_str());
  return 0;
}

} // namespace holdfast
