#include "holdfast/Simulation.hpp"
#include "holdfast/CompactSchurPreconditioner.hpp"
#include "holdfast/DivergenceTest.hpp"
#include "holdfast/LinearStallTest.hpp"
#include "holdfast/NewtonStepLimit.hpp"
#include "holdfast/Output.hpp"
#include "holdfast/StabilisedLeastSquaresCommutator.hpp"
#include "holdfast/RefiningSecantLineSearch.hpp"
#include "holdfast/Xdmf.hpp"
#include "holdfast/SimpleSolver.hpp"
#include "holdfast/SolverDefaults.hpp"
#include "models/Registry.hpp"
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>

namespace holdfast {

namespace {
volatile std::sig_atomic_t gStopSignal = 0;
extern "C" void OnStopSignal(int signo) {
  gStopSignal = signo;
  std::signal(signo, SIG_DFL); // a second signal ends the run at once
}
} // namespace

Simulation::~Simulation() {
  if (csv_) fclose(csv_);
  TSDestroy(&ts_);
  VecDestroy(&U_);
  MatDestroy(&J_);
  MatDestroy(&P_);
  MatDestroy(&compactSchur_);
  MatDestroy(&followerJ_);
  MatDestroy(&followerBlock_);
  KSPDestroy(&followerKsp_);
  ISDestroy(&followerIS_);
}

PetscErrorCode Simulation::setUp(MPI_Comm comm) {
  comm_ = comm;
  PetscCall(RegisterRefiningSecantLineSearch());
  PetscCall(RegisterStabilisedLeastSquaresCommutator());
  char dir[PETSC_MAX_PATH_LEN];
  std::snprintf(dir, sizeof dir, "%s", opt_.outputDir.c_str());
  PetscBool quiet = PETSC_FALSE;
  const char *integrators[] = {"ts", "bdf2", "ida"};
  PetscInt integrator = 0;
  const char *measures[] = {"speed", "flux"};
  PetscInt measure = (PetscInt)opt_.courantMeasure;
  char restartFile[PETSC_MAX_PATH_LEN] = "";
  PetscOptionsBegin(comm, NULL, "Run control", "holdfast");
  PetscCall(PetscOptionsReal("-holdfast_time_end", "End time [s]", NULL, opt_.timeEnd, &opt_.timeEnd, NULL));
  PetscCall(
      PetscOptionsReal("-holdfast_dt", "Initial time step [s]", NULL, opt_.timeStep, &opt_.timeStep, NULL));
  PetscCall(PetscOptionsReal("-holdfast_dt_max", "Largest time step, 0 for none [s]", NULL, opt_.timeStepMax,
                             &opt_.timeStepMax, NULL));
  PetscCall(PetscOptionsReal("-holdfast_cfl_max",
                             "Courant number the adaptive step aims at, 0 for a fixed step [-]", NULL,
                             opt_.cflMax, &opt_.cflMax, NULL));
  PetscCall(PetscOptionsEList("-holdfast_cfl_measure",
                              "Courant number of a cell: speed, |v| dt sum(A) / (2 V), a bound over the "
                              "velocity's direction; or flux, dt sum(|v.n| A) / (2 V), the textbook measure "
                              "and OpenFOAM's (on a square cell half the speed measure for a velocity along "
                              "an axis)",
                              NULL, measures, 2, measures[measure], &measure, NULL));
  PetscCall(
      PetscOptionsInt("-holdfast_newton_target",
                      "Newton iterations a step aims at: after a step that took more, the next is cut "
                      "by target / iterations (at most to half), so that it stays clear of the step at "
                      "which Newton fails; at or under it the Courant or fixed-step rule sets the step; "
                      "0: no limit [-]",
                      NULL, opt_.newtonTarget, &opt_.newtonTarget, NULL));
  PetscCall(PetscOptionsInt("-holdfast_steps_max", "Largest number of time steps", NULL, opt_.maxSteps,
                            &opt_.maxSteps, NULL));
  PetscCall(PetscOptionsReal("-holdfast_output_interval",
                             "Simulated time between HDF5/CSV snapshots, 0 for first and last only [s]", NULL,
                             opt_.outputInterval, &opt_.outputInterval, NULL));
  PetscCall(PetscOptionsString("-holdfast_output", "Output directory", NULL, dir, dir, sizeof dir, NULL));
  PetscCall(PetscOptionsBool("-holdfast_quiet", "No progress line per step", NULL, quiet, &quiet, NULL));
  PetscCall(
      PetscOptionsEList("-holdfast_integrator",
                        "Time integrator: PETSc TS (-ts_type beuler|bdf|cn); bdf2, holdfast's variable-step "
                        "BDF2 on TS's implicit Euler step (fixed or Courant-driven steps, its history in "
                        "the checkpoints, so restarts repeat the run); or SUNDIALS IDA (variable-order BDF "
                        "with error control, -ida_rtol/-ida_atol)",
                        NULL, integrators, 3, integrators[0], &integrator, NULL));
  PetscCall(PetscOptionsReal("-ida_rtol", "IDA relative tolerance of the local error test [-]", NULL,
                             opt_.idaRtol, &opt_.idaRtol, NULL));
  PetscCall(PetscOptionsReal("-ida_atol", "IDA absolute tolerance of the local error test [state units]",
                             NULL, opt_.idaAtol, &opt_.idaAtol, NULL));
  PetscCall(PetscOptionsReal(
      "-holdfast_checkpoint_interval",
      "Simulated time between checkpoints (output/checkpoint.NNNNNN.h5, the last two kept), 0 "
      "for none [s]",
      NULL, opt_.checkpointInterval, &opt_.checkpointInterval, NULL));
  PetscCall(PetscOptionsReal("-holdfast_checkpoint_wall", "Wall time between checkpoints, 0 for none [min]",
                             NULL, opt_.checkpointWall, &opt_.checkpointWall, NULL));
  PetscCall(
      PetscOptionsString("-holdfast_restart",
                         "Continue from this checkpoint, on any number of ranks, appending to the output "
                         "directory's series (the scene's options must be the same)",
                         NULL, restartFile, restartFile, sizeof restartFile, NULL));
  PetscOptionsEnd();
  opt_.restart = restartFile;
  PetscCheck(std::isfinite(opt_.checkpointInterval) && opt_.checkpointInterval >= 0 &&
                 std::isfinite(opt_.checkpointWall) && opt_.checkpointWall >= 0,
             comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_checkpoint_interval [s] and -holdfast_checkpoint_wall [min] must be finite and not "
             "negative");
  opt_.courantMeasure = (CourantMeasure)measure;
  opt_.bdf2 = integrator == 1;
  opt_.ida = integrator == 2;
  PetscCheck(opt_.newtonTarget >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_newton_target must not be negative, got %" PetscInt_FMT, opt_.newtonTarget);
  PetscCheck(opt_.newtonTarget == 0 || !opt_.ida, comm, PETSC_ERR_ARG_INCOMP,
             "-holdfast_newton_target sets TS's step; IDA chooses its own (-ida_rtol, -ida_atol)");
  PetscCheck(opt_.idaRtol > 0 && opt_.idaAtol > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-ida_rtol and -ida_atol must be positive");
  opt_.outputDir = dir;
  opt_.quiet = quiet;
  PetscCheck(opt_.timeEnd > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-holdfast_time_end must be positive [s]");
  PetscCheck(opt_.timeStep > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-holdfast_dt must be positive [s]");
  PetscCheck(opt_.cflMax >= 0 && opt_.timeStepMax >= 0 && opt_.outputInterval >= 0, comm,
             PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_cfl_max, -holdfast_dt_max and -holdfast_output_interval must not be negative");

  PetscCall(CreateMesh(comm, &mesh_));
  PetscCall(CreatePhysics(comm, mesh_, &physics_));
  PetscCall(setUpSection());
  PetscCall(fieldSets_.create(mesh_.dm, physics_->layout()));
  assembler_ = std::make_unique<Assembler>(mesh_, *physics_);
  PetscCall(assembler_->setUp());

  PetscCall(DMCreateGlobalVector(mesh_.dm, &U_));
  PetscCall(PetscObjectSetName((PetscObject)U_, "state"));
  PetscCall(VecSet(U_, 0.0));
  PetscScalar *u;
  PetscCall(VecGetArray(U_, &u));
  for (PetscInt c = 0; c < mesh_.numCells; ++c)
    if (assembler_->ownedIndex(c) >= 0) physics_->initialState(mesh_.cells[c], &u[assembler_->ownedIndex(c)]);
  std::vector<double> G(physics_->layout().globals, 0.0);
  physics_->initialGlobals(G.data());
  assembler_->setGlobalValues(u, G.data());
  PetscCall(VecRestoreArray(U_, &u));
  PetscCall(setUpSolver());
  PetscCall(
      checkpoint_.setUp(mesh_, *assembler_, U_, physics_->layout().components, physics_->layout().globals));
  nextCheckpoint_ = opt_.checkpointInterval;
  if (!opt_.restart.empty()) PetscCall(restart());
  return 0;
}

// The state, time, step and output clocks of the checkpoint, and the state before it for the step
// predictor and holdfast's BDF2. PETSc's TSBDF (-ts_type bdf) starts again with its own start step: its
// levels are private to it.
PetscErrorCode Simulation::restart() {
  RunClock clock;
  std::vector<double> G, Gprevious;
  Vec previous;
  PetscCall(VecDuplicate(U_, &previous));
  PetscCall(checkpoint_.read(opt_.restart, U_, &G, &clock, previous, &Gprevious));
  for (auto [V, g] : {std::pair<Vec, std::vector<double> *>{U_, &G}, {previous, &Gprevious}}) {
    if (g->empty()) continue;
    PetscScalar *u;
    PetscCall(VecGetArray(V, &u));
    assembler_->setGlobalValues(u, g->data());
    PetscCall(VecRestoreArray(V, &u));
  }
  PetscCall(history_.restore(U_, previous, clock.previousStep));
  PetscCall(VecDestroy(&previous));
  PetscCheck(clock.time < opt_.timeEnd, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "The checkpoint %s is at t = %g s, not before -holdfast_time_end %g s", opt_.restart.c_str(),
             clock.time, opt_.timeEnd);
  PetscCall(TSSetTime(ts_, clock.time));
  PetscCall(TSSetStepNumber(ts_, clock.step));
  PetscCall(TSSetTimeStep(ts_, std::min(clock.nextStep, opt_.timeEnd - clock.time)));
  snapshots_ = clock.snapshots;
  snapshot_ = (int)snapshots_.size();
  nextOutput_ = clock.nextOutput;
  nextCheckpoint_ = clock.time + opt_.checkpointInterval;
  restartStep_ = clock.step;
  restartWall_ = clock.wall;
  PetscCall(PetscPrintf(comm_, "holdfast: continuing from %s at t = %g s, step %d\n", opt_.restart.c_str(),
                        clock.time, (int)clock.step));
  return 0;
}

// series.csv up to and with the restart step's row (a run killed after its checkpoint wrote more), opened to
// append.
PetscErrorCode Simulation::reopenSeries(PetscInt step) {
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  const std::string path = opt_.outputDir + "/series.csv";
  int ok = 1;
  if (!rank) {
    std::ifstream in(path);
    std::string line, kept;
    long last = -1;
    ok = (bool)std::getline(in, line);
    if (ok) kept = line + "\n";
    while (ok && std::getline(in, line)) {
      if (line.empty() || line.find(',') == std::string::npos) break; // a row cut short by a kill
      char *end = nullptr;
      const long rowStep = std::strtol(line.c_str(), &end, 10);
      if (end == line.c_str() || *end != ',' || rowStep > step) break;
      kept += line + "\n";
      last = rowStep;
    }
    in.close();
    ok = ok ? (last == step ? 1 : -1) : 0; // -1: the series is of another run
    if (ok == 1 && (csv_ = fopen(path.c_str(), "w"))) {
      fputs(kept.c_str(), csv_);
      fflush(csv_);
    } else if (ok == 1)
      ok = 0;
  }
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm_));
  PetscCheck(
      ok >= 0, comm_, PETSC_ERR_ARG_INCOMP,
      "-holdfast_restart: %s has no row of the checkpoint's step %d, so the checkpoint is not of the run "
      "that wrote it; restart into that run's -holdfast_output",
      path.c_str(), (int)step);
  PetscCheck(ok, comm_, PETSC_ERR_FILE_OPEN,
             "-holdfast_restart: cannot continue %s (the run's series, in -holdfast_output)", path.c_str());
  return 0;
}

// output/checkpoint.<step>.h5; the one before the previous is removed.
PetscErrorCode Simulation::writeCheckpoint(PetscInt step, double time, double now, Vec U) {
  char name[64];
  std::snprintf(name, sizeof name, "/checkpoint.%06d.h5", (int)step);
  RunClock clock;
  clock.time = time;
  clock.step = step;
  PetscReal next;
  PetscCall(TSGetTimeStep(ts_, &next)); // IDA's next step, which it keeps there
  clock.nextStep = plannedStep_ > 0 ? plannedStep_ : next;
  clock.nextOutput = nextOutput_;
  clock.wall = now - wallStart_;
  clock.snapshots = snapshots_;
  std::vector<double> G, Gprevious;
  PetscCall(assembler_->globalValues(U, &G));
  Vec previous = history_.previous();
  clock.previousStep = history_.previousStep();
  if (previous) PetscCall(assembler_->globalValues(previous, &Gprevious));
  lastCheckpoint_ = opt_.outputDir + name;
  PetscCall(checkpoint_.write(lastCheckpoint_, U, G, clock, previous, Gprevious));
  checkpoints_.push_back(lastCheckpoint_);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (checkpoints_.size() > 2) {
    if (!rank) std::remove(checkpoints_.front().c_str());
    checkpoints_.erase(checkpoints_.begin());
  }
  lastCheckpointWall_ = now;
  while (opt_.checkpointInterval > 0 && nextCheckpoint_ <= time + 1e-12 * opt_.timeEnd)
    nextCheckpoint_ += opt_.checkpointInterval;
  return 0;
}

PetscErrorCode Simulation::setUpSection() {
  const Layout &L = physics_->layout();
  PetscSection s;
  PetscCall(PetscSectionCreate(comm_, &s));
  PetscCall(PetscSectionSetNumFields(s, (PetscInt)L.fields.size()));
  for (size_t f = 0; f < L.fields.size(); ++f) {
    PetscCall(PetscSectionSetFieldName(s, (PetscInt)f, L.fields[f].name.c_str()));
    PetscCall(PetscSectionSetFieldComponents(s, (PetscInt)f, L.fields[f].components));
  }
  PetscInt pStart, pEnd;
  PetscCall(DMPlexGetChart(mesh_.dm, &pStart, &pEnd));
  PetscCall(PetscSectionSetChart(s, pStart, pEnd));
  for (PetscInt c = 0; c < mesh_.numCells; ++c) {
    PetscCall(PetscSectionSetDof(s, c, L.components));
    for (size_t f = 0; f < L.fields.size(); ++f)
      if (!L.fields[f].global())
        PetscCall(PetscSectionSetFieldDof(s, c, (PetscInt)f, L.fields[f].components));
  }
  if (L.globals > 0) { // the global unknowns, on one vertex of the first rank
    PetscInt host = mesh_.globalHost, found;
    PetscCallMPI(MPI_Allreduce(&host, &found, 1, MPIU_INT, MPI_MAX, comm_));
    PetscCheck(found >= 0, comm_, PETSC_ERR_SUP,
               "The first rank holds no vertex of its own to carry the %d global unknowns: a finer mesh or "
               "fewer ranks",
               L.globals);
    if (host >= 0) {
      PetscCall(PetscSectionSetDof(s, host, L.globals));
      for (size_t f = 0; f < L.fields.size(); ++f)
        if (L.fields[f].global())
          PetscCall(PetscSectionSetFieldDof(s, host, (PetscInt)f, L.fields[f].components));
    }
  }
  PetscCall(PetscSectionSetUp(s));
  PetscCall(DMSetLocalSection(mesh_.dm, s));
  PetscCall(PetscSectionDestroy(&s));
  return 0;
}

// Newton's matrix, J_, and the preconditioning matrix P_ when it is another. The operator is always the
// exact Jacobian (of the leaders, with the followers after the step): a smaller preconditioning matrix
// changes the Krylov iterations, never Newton's.
PetscErrorCode Simulation::createMatrices() {
  const char *stencils[] = {"exact", "one-ring"};
  PetscInt stencil = 0;
  PetscOptionsBegin(comm_, NULL, "Preconditioning matrix", "holdfast");
  PetscCall(PetscOptionsEList("-holdfast_pc_stencil",
                              "Stencil of the matrix the preconditioner is built from: the exact Jacobian "
                              "(two face rings), or its one-ring part (the cell and its face neighbours, "
                              "each second-ring entry summed into the neighbour it comes through), whose LU "
                              "fills less; the operator stays exact, so -ksp_type preonly is then no exact "
                              "solve",
                              NULL, stencils, 2, stencils[stencil], &stencil, NULL));
  PetscOptionsEnd();
  const Assembler::Part part = followersAfter_ ? Assembler::Part::Leaders : Assembler::Part::All;
  PetscCall(assembler_->createMatrix(&J_, Assembler::Stencil::Exact, part));
  if (stencil == 1) PetscCall(assembler_->createMatrix(&P_, Assembler::Stencil::OneRing, part));
  return 0;
}

// A field no other equation reads need not be in Newton's system: each step solves the others with it
// held, then it alone, with the others at their new values. Its equation is linear in itself (the
// displacement's transport by a given velocity, the elliptic solid velocity), so that is one linear solve.
PetscErrorCode Simulation::chooseFollowers(bool monolithic) {
  const char *modes[] = {"after", "coupled"};
  PetscInt mode = 0;
  PetscBool set;
  PetscOptionsBegin(comm_, NULL, "Followers", "holdfast");
  PetscCall(PetscOptionsEList(
      "-holdfast_followers",
      "Fields no other equation reads (the Eulerian displacement, its elliptic solid velocity): solved after "
      "each step's Newton solve of the others, with them held, in one linear solve (-followers_ksp_*, "
      "-followers_pc_*); or coupled in Newton's system. After needs the monolithic driver on TS's "
      "implicit Euler step (or holdfast's BDF2 on it); elsewhere they are coupled",
      NULL, modes, 2, modes[mode], &mode, &set));
  PetscOptionsEnd();
  char tsType[64] = TSBEULER;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-ts_type", tsType, sizeof tsType, NULL));
  const bool possible = monolithic && !opt_.ida && std::string(tsType) == TSBEULER;
  const bool any = physics_->layout().anyFollower();
  PetscCheck(!(set && mode == 0 && any && !possible), comm_, PETSC_ERR_ARG_INCOMP,
             "-holdfast_followers after needs the monolithic driver on TS's implicit Euler step "
             "(-holdfast_integrator ts or bdf2, no -ts_type but beuler): use -holdfast_followers coupled");
  followersAfter_ = mode == 0 && any && possible;
  assembler_->splitFollowers(followersAfter_);
  return 0;
}

PetscErrorCode Simulation::setUpFollowerSolve() {
  PetscCall(fieldSets_.followers(&followerIS_));
  PetscCall(assembler_->createMatrix(&followerJ_, Assembler::Stencil::Exact, Assembler::Part::Followers));
  PetscCall(KSPCreate(comm_, &followerKsp_));
  PetscCall(KSPSetOptionsPrefix(followerKsp_, "followers_"));
  PetscCall(KSPSetType(followerKsp_, KSPGMRES));
  PetscCall(KSPSetTolerances(followerKsp_, 1e-8, PETSC_DEFAULT, PETSC_DEFAULT, 200));
  PetscCall(KSPSetFromOptions(followerKsp_));
  PetscCall(TSSetPostStage(ts_, PostStage));
  return 0;
}

// After the step's Newton solve converged on the leaders, with the followers held at the step's first
// iterate: the followers' rows at that state, F(X), and their own block of the Jacobian, A, give their
// value X - A^-1 F(X), exactly, as their equations are linear in them. A failed solve fails the step.
PetscErrorCode Simulation::PostStage(TS ts, PetscReal t, PetscInt, Vec *Y) {
  Simulation *sim;
  PetscCall(TSGetApplicationContext(ts, &sim));
  PetscCall(sim->solveFollowers(ts, t, Y[0]));
  return 0;
}

PetscErrorCode Simulation::solveFollowers(TS ts, double t, Vec X) {
  SNES snes;
  SNESConvergedReason converged;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESGetConvergedReason(snes, &converged));
  if (converged < 0) return 0; // the step is rejected anyway
  Vec U0, euler, F, Ff, Xf, step;
  PetscReal dt;
  PetscCall(TSGetSolution(ts, &U0)); // still the step's start
  PetscCall(TSGetTimeStep(ts, &dt));
  PetscCall(DMGetGlobalVector(mesh_.dm, &euler));
  PetscCall(DMGetGlobalVector(mesh_.dm, &F));
  PetscCall(VecWAXPY(euler, -1.0, U0, X));
  PetscCall(VecScale(euler, 1.0 / dt));
  Vec rate = euler;
  double shift = 1.0 / dt;
  if (bdf2_.active()) {
    PetscCall(bdf2_.rate(dt, euler, &rate));
    shift *= bdf2_.shiftFactor(dt);
  }
  PetscCall(evaluateResidual(t, dt, X, rate, F, operatorStep_));
  PetscCall(evaluateJacobian(t, dt, shift, X, rate, nullptr, nullptr, operatorStep_, -1, followerJ_));
  PetscCall(MatCreateSubMatrix(followerJ_, followerIS_, followerIS_,
                               followerBlock_ ? MAT_REUSE_MATRIX : MAT_INITIAL_MATRIX, &followerBlock_));
  PetscCall(KSPSetOperators(followerKsp_, followerBlock_, followerBlock_));
  PetscCall(MatCreateVecs(followerBlock_, &step, NULL));
  PetscCall(VecGetSubVector(F, followerIS_, &Ff));
  PetscCall(KSPSolve(followerKsp_, Ff, step));
  PetscCall(VecRestoreSubVector(F, followerIS_, &Ff));
  KSPConvergedReason reason;
  PetscInt its;
  PetscCall(KSPGetConvergedReason(followerKsp_, &reason));
  PetscCall(KSPGetIterationNumber(followerKsp_, &its));
  followerKrylov_ += its;
  if (reason < 0) {
    PetscCall(PetscInfo(ts, "holdfast: the followers' linear solve failed (%s): the step is rejected\n",
                        KSPConvergedReasons[reason]));
    PetscCall(SNESSetConvergedReason(snes, SNES_DIVERGED_LINEAR_SOLVE));
  } else {
    PetscCall(VecGetSubVector(X, followerIS_, &Xf));
    PetscCall(VecAXPY(Xf, -1.0, step));
    PetscCall(VecRestoreSubVector(X, followerIS_, &Xf));
  }
  PetscCall(VecDestroy(&step));
  PetscCall(DMRestoreGlobalVector(mesh_.dm, &F));
  PetscCall(DMRestoreGlobalVector(mesh_.dm, &euler));
  return 0;
}

PetscErrorCode Simulation::setUpSolver() {
  PetscCall(SetSolverDefaults(comm_, physics_->layout(), !opt_.ida));
  const char *drivers[] = {"monolithic", "simple"}, *predictors[] = {"none", "linear"},
             *couplings[] = {"monolithic", "partitioned"};
  PetscInt driver = 0, predictor = 1, coupling = 0, stall = 0, reuseIts = 0;
  PetscReal relaxation = 0.025;
  PetscOptionsBegin(comm_, NULL, "Driver", "holdfast");
  PetscCall(PetscOptionsEList("-holdfast_driver",
                              "Nonlinear solver of each step: monolithic Newton-Krylov, or segregated SIMPLE",
                              NULL, drivers, 2, drivers[driver], &driver, NULL));
  PetscCall(PetscOptionsEList("-holdfast_predictor",
                              "First iterate of a step (implicit Euler, holdfast's BDF2, Crank-Nicolson): "
                              "the last state, or its linear extrapolation from the last two",
                              NULL, predictors, 2, predictors[predictor], &predictor, NULL));
  PetscCall(PetscOptionsEList(
      "-holdfast_globals_coupling",
      "The global unknowns (a hull's roll) and the cells: one Newton system, or partitioned (each Newton "
      "iterate moves the cells with the globals frozen and the globals, under-relaxed, with the cells "
      "frozen; the iteration converges to the same solution where it converges)",
      NULL, couplings, 2, couplings[coupling], &coupling, NULL));
  PetscCall(PetscOptionsReal("-holdfast_globals_relaxation",
                             "Partitioned coupling: the share of their step the globals take in each iterate "
                             "(the thesis' 0.025) [-]",
                             NULL, relaxation, &relaxation, NULL));
  PetscCall(
      PetscOptionsInt("-holdfast_stall_iterations",
                      "VI Newton (-snes_type vinewton*) of the monolithic coupling: a solve whose residual "
                      "has not halved over this many iterations fails (DIVERGED_LOCAL_MIN) and its step is "
                      "retried smaller; 0 for never [-]",
                      NULL, stall, &stall, NULL));
  PetscCall(PetscOptionsInt("-holdfast_linear_stall_iterations",
                            "Monolithic Newton: a Krylov solve whose residual has not halved over this many "
                            "iterations fails (DIVERGED_ITS) before -ksp_max_it, and its step is retried "
                            "smaller; 0 for never [-]",
                            NULL, linearStall_, &linearStall_, NULL));
  PetscCall(PetscOptionsInt("-holdfast_pc_reuse_its",
                            "Monolithic Newton: keep the preconditioner (an LU's factors) across Newton "
                            "iterations and steps until a Krylov solve on it needs this many iterations, "
                            "then rebuild it; 0 rebuilds at every Jacobian (or as -snes_lag_preconditioner "
                            "says) [-]",
                            NULL, reuseIts, &reuseIts, NULL));
  PetscOptionsEnd();
  PetscCheck(stall >= 0, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_stall_iterations must not be negative, got %" PetscInt_FMT, stall);
  PetscCheck(linearStall_ >= 0, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_linear_stall_iterations must not be negative, got %" PetscInt_FMT, linearStall_);
  PetscCall(chooseFollowers(driver == 0));
  PetscCall(TSCreate(comm_, &ts_));
  PetscCall(TSSetDM(ts_, mesh_.dm));
  PetscCall(TSSetType(ts_, TSBEULER));
  PetscCall(TSSetIFunction(ts_, NULL, IFunction, this));
  PetscCall(createMatrices());
  PetscCall(TSSetIJacobian(ts_, J_, P_ ? P_ : J_, IJacobian, this));
  PetscCall(TSSetTime(ts_, 0.0));
  PetscCall(TSSetTimeStep(ts_, opt_.timeStep));
  PetscCall(TSSetMaxTime(ts_, opt_.timeEnd));
  PetscCall(TSSetMaxSteps(ts_, opt_.maxSteps));
  PetscCall(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetMaxSNESFailures(ts_, -1)); // a failed Newton solve rejects the step; TSAdapt retries smaller
  PetscCall(TSSetErrorIfStepFails(ts_, PETSC_FALSE)); // run() reports it, after saving the last good state
  PetscCall(TSMonitorSet(ts_, Monitor, this, NULL));
  PetscCall(TSSetPostStep(ts_, PostStep));
  PetscCall(TSSetApplicationContext(ts_, this));
  TSAdapt adapt;
  PetscCall(TSGetAdapt(ts_, &adapt));
  PetscCall(TSAdaptSetType(adapt, TSADAPTNONE));
  PetscCall(TSSetFromOptions(ts_));
  {
    SNES snes;
    PetscCall(TSGetSNES(ts_, &snes));
    PetscCall(attachCompactSchur(snes));
  }
  PetscCall(excludeAlgebraicFromErrorTest());
  if (followersAfter_) PetscCall(setUpFollowerSolve());
  const bool partitioned = coupling == 1;
  PetscCheck(!partitioned || physics_->layout().globals > 0, comm_, PETSC_ERR_ARG_INCOMP,
             "-holdfast_globals_coupling partitioned: this scene has no global unknowns");
  PetscCheck(!partitioned || (std::isfinite(relaxation) && relaxation > 0 && relaxation <= 1), comm_,
             PETSC_ERR_ARG_OUTOFRANGE, "-holdfast_globals_relaxation must lie in (0, 1], got %g", relaxation);
  PetscCheck(!partitioned || (driver == 0 && !opt_.ida), comm_, PETSC_ERR_SUP,
             "-holdfast_globals_coupling partitioned: for the monolithic driver with PETSc TS");
  assembler_->decoupleGlobals(partitioned);
  globalsRelaxation_ = partitioned ? relaxation : 1.0;
  auto simple = std::make_unique<SimpleSolver>(physics_->layout());
  PetscCall(simple->readOptions(comm_)); // checked and listed in -help whichever driver runs
  if (driver == 1) {
    SNES snes;
    PetscCall(TSGetSNES(ts_, &snes));
    PetscCall(simple->attach(snes));
    simple_ = std::move(simple);
  } else if (physics_->layout().anyBounded() || partitioned) {
    SNES snes;
    SNESLineSearch ls;
    PetscCall(TSGetSNES(ts_, &snes));
    PetscCall(SNESGetLineSearch(snes, &ls));
    PetscBool vi;
    PetscCall(PetscObjectTypeCompareAny((PetscObject)snes, &vi, SNESVINEWTONRSLS, SNESVINEWTONSSLS, ""));
    if (vi) {
      PetscCall(setVariableBounds(snes));
      // the partitioned coupling converges linearly, by its under-relaxation: no stall test for it
      PetscCall(AddDivergenceTest(snes, partitioned ? 0 : stall));
    }
    if (partitioned || !vi)
      PetscCall(SNESLineSearchSetPreCheck(ls, partitioned ? PartitionedStep : ProjectIntoBounds, this));
  }
  PetscCheck(opt_.newtonTarget == 0 || driver == 0, comm_, PETSC_ERR_SUP,
             "-holdfast_newton_target: for the monolithic driver (Newton's iterations)");
  {
    TSAdapt adapt;
    TSAdaptType adaptType;
    PetscCall(TSGetAdapt(ts_, &adapt));
    PetscCall(TSAdaptGetType(adapt, &adaptType));
    PetscCheck(opt_.newtonTarget == 0 || std::string(adaptType) == TSADAPTNONE, comm_, PETSC_ERR_ARG_INCOMP,
               "-holdfast_newton_target limits the Courant or fixed step; -ts_adapt_type %s sets its own",
               adaptType);
  }
  PetscCheck(reuseIts == 0 || (driver == 0 && !opt_.ida), comm_, PETSC_ERR_SUP,
             "-holdfast_pc_reuse_its: for the monolithic driver with PETSc TS");
  if (driver == 0) {
    SNES snes;
    KSP ksp;
    PetscCall(TSGetSNES(ts_, &snes));
    PetscCall(SNESGetKSP(snes, &ksp));
    PetscCall(AddLinearStallTest(ksp, linearStall_));
  }
  if (reuseIts != 0) { // setUp refuses a negative count
    SNES snes;
    PetscCall(TSGetSNES(ts_, &snes));
    PetscCall(pcReuse_.setUp(snes, reuseIts));
  }
  // Where Newton's unknown is the state at the end of the step; BDF2 extrapolates its own history, and
  // TSTHETA's midpoint form solves for the state inside the step.
  PetscBool oneStep;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)ts_, &oneStep, TSBEULER, TSCN, ""));
  if (opt_.bdf2) {
    TSAdapt adapt;
    TSAdaptType adaptType;
    PetscCall(TSGetAdapt(ts_, &adapt));
    PetscCall(TSAdaptGetType(adapt, &adaptType));
    PetscBool euler;
    PetscCall(PetscObjectTypeCompare((PetscObject)ts_, TSBEULER, &euler));
    PetscCheck(euler && std::string(adaptType) == TSADAPTNONE, comm_, PETSC_ERR_ARG_INCOMP,
               "-holdfast_integrator bdf2 runs on TS's implicit Euler step with holdfast's step control: "
               "drop -ts_type and -ts_adapt_type (for BDF with error control: -ts_type bdf -ts_adapt_type "
               "basic, or -holdfast_integrator ida)");
    PetscCall(history_.setUp(U_));
    PetscCall(bdf2_.setUp(history_));
  }
  if (predictor == 1 && oneStep) {
    PetscCall(history_.setUp(U_));
    PetscCall(predictor_.setUp(ts_, fieldSets_, history_));
  }
  return 0;
}

PetscErrorCode Simulation::attachCompactSchur(SNES snes) {
  const Layout &L = physics_->layout();
  const int ip = L.find(FieldRole::Pressure);
  PetscCall(AttachCompactSchurPreconditioner(snes, *assembler_, ip >= 0 ? L.fields[ip].offset : -1,
                                             &compactSchur_));
  return 0;
}

// With TS error control (-ts_adapt_type basic), an algebraic field (the pressure, an elliptic solid
// velocity) has no local truncation error of its own: its tolerances are made infinite, as IDA's error
// test leaves it out.
PetscErrorCode Simulation::excludeAlgebraicFromErrorTest() {
  const Layout &L = physics_->layout();
  bool any = false;
  for (const FieldInfo &f : L.fields) any = any || !f.differential;
  if (!any) return 0;
  PetscReal atol, rtol;
  PetscCall(TSGetTolerances(ts_, &atol, NULL, &rtol, NULL));
  Vec va, vr;
  PetscCall(VecDuplicate(U_, &va));
  PetscCall(VecDuplicate(U_, &vr));
  PetscCall(VecSet(va, atol));
  PetscCall(VecSet(vr, rtol));
  for (size_t f = 0; f < L.fields.size(); ++f)
    if (!L.fields[f].differential) {
      PetscCall(fieldSets_.set(va, (int)f, PETSC_MAX_REAL));
      PetscCall(fieldSets_.set(vr, (int)f, PETSC_MAX_REAL));
    }
  PetscCall(TSSetTolerances(ts_, atol, va, rtol, vr));
  PetscCall(VecDestroy(&va));
  PetscCall(VecDestroy(&vr));
  return 0;
}

// With -snes_type vinewtonrsls or vinewtonssls the bounded fields' bounds make the step a variational
// inequality: an entry at its bound whose equation pushes it out leaves Newton's system (reduced space) or
// is complemented (semismooth), where clipping Newton's step would leave the rows that couple to it the
// residual of the change it cut.
PetscErrorCode Simulation::setVariableBounds(SNES snes) {
  PetscBool rs, split;
  KSP ksp;
  PC pc;
  PetscCall(PetscObjectTypeCompare((PetscObject)snes, SNESVINEWTONRSLS, &rs));
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PetscObjectTypeCompare((PetscObject)pc, PCFIELDSPLIT, &split));
  PetscCheck(!(rs && split), comm_, PETSC_ERR_SUP,
             "-snes_type vinewtonrsls solves on the free entries only, and -pc_type fieldsplit cannot split "
             "that reduced system: use -snes_type vinewtonssls, or a preconditioner that does not split "
             "fields (-pc_type lu -pc_factor_mat_solver_type mumps)");
  Vec lower, upper;
  PetscCall(VecDuplicate(U_, &lower));
  PetscCall(VecDuplicate(U_, &upper));
  PetscCall(fieldSets_.bounds(lower, upper));
  PetscCall(SNESVISetVariableBounds(snes, lower, upper));
  PetscCall(VecDestroy(&lower));
  PetscCall(VecDestroy(&upper));
  return 0;
}

// The next iterate is X - lambda Y; clip Y so that X - Y (and so every lambda in (0, 1]) stays within
// the physical bounds of the bounded components.
PetscErrorCode Simulation::ProjectIntoBounds(SNESLineSearch, Vec X, Vec Y, PetscBool *changed, void *ctx) {
  PetscCall(static_cast<Simulation *>(ctx)->fieldSets_.boundStep(X, Y, changed));
  return 0;
}

// An option nobody read is a typo or an option of another scene (an options file shared by scenes): a
// warning, not an error, once the first step has made every solver read its own. Options that PETSc reads
// only at the end (-log_view) are left out.
PetscErrorCode Simulation::warnUnusedOptions() const {
  PetscInt n;
  char **names, **values;
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  for (PetscInt i = 0; i < n; ++i) {
    const std::string name = names[i][0] == '-' ? names[i] + 1 : names[i];
    bool late = false;
    for (const char *prefix : {"log", "malloc", "options_left", "memory_view", "info", "history", "objects"})
      late = late || name.rfind(prefix, 0) == 0;
    if (!late)
      PetscCall(PetscPrintf(comm_,
                            "holdfast: warning: option -%s was given but not used (unknown, or not read "
                            "by this scene; -help lists its options)\n",
                            name.c_str()));
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  return 0;
}

// A partitioned iterate: the globals take their share of the step (their Newton step with the cells
// frozen), then the bounds.
PetscErrorCode Simulation::PartitionedStep(SNESLineSearch ls, Vec X, Vec Y, PetscBool *changed, void *ctx) {
  auto *sim = static_cast<Simulation *>(ctx);
  const Layout &L = sim->physics_->layout();
  for (size_t f = 0; f < L.fields.size(); ++f)
    if (L.fields[f].global()) PetscCall(sim->fieldSets_.scale(Y, (int)f, sim->globalsRelaxation_));
  PetscCall(ProjectIntoBounds(ls, X, Y, changed, ctx));
  *changed = PETSC_TRUE;
  return 0;
}

PetscErrorCode Simulation::evaluateResidual(double time, double dt, Vec U, Vec Udot, Vec F,
                                            double fixedOperatorStep) {
  Vec Ul;
  PetscCall(DMGetLocalVector(mesh_.dm, &Ul));
  PetscCall(DMGlobalToLocal(mesh_.dm, U, INSERT_VALUES, Ul));
  const PetscScalar *u, *ud;
  PetscScalar *f;
  PetscCall(VecGetArrayRead(Ul, &u));
  PetscCall(VecGetArrayRead(Udot, &ud));
  PetscCall(VecGetArray(F, &f));
  StepContext ctx{time, dt, fixedOperatorStep};
  PetscCall(assembler_->residual(ctx, u, ud, f));
  PetscCall(VecRestoreArray(F, &f));
  PetscCall(VecRestoreArrayRead(Udot, &ud));
  PetscCall(VecRestoreArrayRead(Ul, &u));
  PetscCall(DMRestoreLocalVector(mesh_.dm, &Ul));
  return 0;
}

PetscErrorCode Simulation::IFunction(TS ts, PetscReal t, Vec U, Vec Udot, Vec F, void *ctx) {
  auto *sim = static_cast<Simulation *>(ctx);
  PetscReal dt;
  PetscCall(TSGetTimeStep(ts, &dt));
  Vec rate = Udot; // Euler's, or BDF2's from it
  if (sim->bdf2_.active()) PetscCall(sim->bdf2_.rate(dt, Udot, &rate));
  PetscCall(sim->evaluateResidual(t, dt, U, rate, F, sim->operatorStep_));
  if (sim->followersAfter_) PetscCall(VecISSet(F, sim->followerIS_, 0.0)); // held: solved after the step
  return 0;
}

PetscErrorCode Simulation::IJacobian(TS ts, PetscReal t, Vec U, Vec Udot, PetscReal shift, Mat A, Mat B,
                                     void *ctx) {
  PetscReal dt;
  PetscCall(TSGetTimeStep(ts, &dt));
  auto *sim = static_cast<Simulation *>(ctx);
  SNES snes;
  PetscInt it;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESGetIterationNumber(snes, &it));
  SNESLineSearch ls;
  PetscReal stepLength = 1;
  PetscCall(SNESGetLineSearch(snes, &ls));
  if (it > 0) PetscCall(SNESLineSearchGetLambda(ls, &stepLength));
  if (sim->pcReuse_.active()) PetscCall(sim->pcReuse_.beforeJacobian(snes, it));
  Vec rate = Udot;
  if (sim->bdf2_.active()) {
    PetscCall(sim->bdf2_.rate(dt, Udot, &rate));
    shift *= sim->bdf2_.shiftFactor(dt);
  }
  PetscCall(
      sim->evaluateJacobian(t, dt, shift, U, rate, A, B, sim->operatorStep_, (int)it, nullptr, stepLength));
  return 0;
}

PetscErrorCode Simulation::evaluateJacobian(double t, double dt, double shift, Vec U, Vec Udot, Mat A, Mat B,
                                            double fixedOperatorStep, int nonlinearIteration, Mat followers,
                                            double stepLength) {
  DM dm = mesh_.dm;
  Vec Ul;
  PetscCall(DMGetLocalVector(dm, &Ul));
  PetscCall(DMGlobalToLocal(dm, U, INSERT_VALUES, Ul));
  const PetscScalar *u, *ud;
  PetscCall(VecGetArrayRead(Ul, &u));
  PetscCall(VecGetArrayRead(Udot, &ud));
  StepContext sc{t, dt, fixedOperatorStep, nonlinearIteration, stepLength};
  if (P_ && A == J_ && B == P_)
    PetscCall(assembler_->jacobian(sc, shift, u, ud, J_, P_, followers));
  else
    PetscCall(assembler_->jacobian(sc, shift, u, ud, B, nullptr, followers));
  PetscCall(VecRestoreArrayRead(Udot, &ud));
  PetscCall(VecRestoreArrayRead(Ul, &u));
  PetscCall(DMRestoreLocalVector(dm, &Ul));
  if (A && A != B && A != J_) { // a matrix-free operator (-snes_mf_operator)
    PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  }
  return 0;
}

PetscErrorCode Simulation::monitorValues(Vec U, double time, std::vector<double> *values) {
  const std::vector<holdfast::Monitor> mons = physics_->monitors();
  const size_t nm = mons.size();
  std::vector<double> sum(nm, 0.0), mx(nm, -1e300), mn(nm, 1e300), cell(nm), face(nm);
  // the cells' gradients and the globals, from the ghosted state
  Vec Ul;
  PetscCall(DMGetLocalVector(mesh_.dm, &Ul));
  PetscCall(DMGlobalToLocalBegin(mesh_.dm, U, INSERT_VALUES, Ul));
  PetscCall(DMGlobalToLocalEnd(mesh_.dm, U, INSERT_VALUES, Ul));
  const StepContext ctx{time, 1.0};
  std::vector<double> G;
  PetscCall(assembler_->globalValues(U, &G));
  const PetscScalar *u;
  const double *Q = nullptr;
  PetscCall(VecGetArrayRead(Ul, &u));
  PetscCall(assembler_->cellGradients(u, ctx, &Q));
  const int nq = assembler_->numGradientValues();
  for (PetscInt c = 0; c < mesh_.numCells; ++c) {
    if (assembler_->ownedIndex(c) < 0) continue;
    const double *uc = &u[assembler_->localIndex(c)];
    physics_->cellMonitors(mesh_.cells[c], uc, &Q[(size_t)c * nq], G.data(), time, cell.data());
    for (size_t m = 0; m < nm; ++m) {
      if (mons[m].boundary) continue;
      sum[m] += cell[m];
      mx[m] = std::max(mx[m], cell[m]);
      mn[m] = std::min(mn[m], cell[m]);
    }
  }
  bool anyBoundary = false;
  for (const auto &m : mons) anyBoundary = anyBoundary || m.boundary;
  for (const FaceGeom &f : mesh_.faces) {
    if (!anyBoundary || f.right >= 0 || assembler_->ownedIndex(f.left) < 0) continue;
    std::fill(face.begin(), face.end(), 0.0);
    physics_->faceMonitors(f, mesh_.cells[f.left], &u[assembler_->localIndex(f.left)],
                           &Q[(size_t)f.left * nq], G.data(), ctx, face.data());
    for (size_t m = 0; m < nm; ++m)
      if (mons[m].boundary) sum[m] += face[m];
  }
  PetscCall(VecRestoreArrayRead(Ul, &u));
  PetscCall(DMRestoreLocalVector(mesh_.dm, &Ul));
  std::vector<double> gsum(nm), gmx(nm), gmn(nm);
  PetscCallMPI(MPI_Allreduce(sum.data(), gsum.data(), (int)nm, MPI_DOUBLE, MPI_SUM, comm_));
  PetscCallMPI(MPI_Allreduce(mx.data(), gmx.data(), (int)nm, MPI_DOUBLE, MPI_MAX, comm_));
  PetscCallMPI(MPI_Allreduce(mn.data(), gmn.data(), (int)nm, MPI_DOUBLE, MPI_MIN, comm_));
  values->resize(nm);
  // a mean over nothing (the centre of gravity of an empty phase) is written as 0, never as NaN
  auto mean = [&](size_t m) { return gsum[mons[m].per] != 0 ? gsum[m] / gsum[mons[m].per] : 0.0; };
  for (size_t m = 0; m < nm; ++m)
    (*values)[m] = mons[m].reduction == Monitor::Sum   ? (mons[m].per >= 0 ? mean(m) : gsum[m])
                   : mons[m].reduction == Monitor::Max ? gmx[m]
                                                       : gmn[m];
  return 0;
}

PetscErrorCode Simulation::errors(double time, std::vector<double> *err) {
  const Layout &L = physics_->layout();
  const int nc = L.components, ip = physics_->gaugedComponent();
  std::vector<double> ex(nc), local(nc + 2, 0.0), global(nc + 2);
  const PetscScalar *u;
  PetscCall(VecGetArrayRead(U_, &u));
  // mean pressure difference (the gauge) first
  for (PetscInt c = 0; c < mesh_.numCells; ++c) {
    const PetscInt o = assembler_->ownedIndex(c);
    if (o < 0 || !physics_->exactSolution(mesh_.cells[c].x, time, ex.data())) continue;
    if (ip >= 0) local[nc] += (u[o + ip] - ex[ip]) * mesh_.cells[c].volume;
    local[nc + 1] += mesh_.cells[c].volume;
  }
  PetscCallMPI(MPI_Allreduce(local.data(), global.data(), nc + 2, MPI_DOUBLE, MPI_SUM, comm_));
  const double gauge = global[nc + 1] > 0 ? global[nc] / global[nc + 1] : 0.0;
  std::fill(local.begin(), local.end(), 0.0);
  for (PetscInt c = 0; c < mesh_.numCells; ++c) {
    const PetscInt o = assembler_->ownedIndex(c);
    if (o < 0 || !physics_->exactSolution(mesh_.cells[c].x, time, ex.data())) continue;
    for (int k = 0; k < nc; ++k) {
      const double e = u[o + k] - ex[k] - (k == ip ? gauge : 0.0);
      local[k] += e * e * mesh_.cells[c].volume;
    }
  }
  PetscCall(VecRestoreArrayRead(U_, &u));
  PetscCallMPI(MPI_Allreduce(local.data(), global.data(), nc, MPI_DOUBLE, MPI_SUM, comm_));
  // one error per field: root of the sum over its components
  err->clear();
  for (const FieldInfo &f : L.fields) {
    double s = 0;
    for (int k = 0; k < f.components && !f.global(); ++k) s += global[f.offset + k];
    err->push_back(std::sqrt(s)); // 0 for a global field: an exact solution is one of the cells
  }
  return 0;
}

// The next step, then a stop asked for by SIGTERM or SIGINT: the step just taken is the last, and the
// checkpoint written after it holds the next step as an uninterrupted run would take it.
PetscErrorCode Simulation::PostStep(TS ts) {
  Simulation *sim;
  PetscCall(TSGetApplicationContext(ts, &sim));
  Vec U;
  PetscReal t, tPrev;
  PetscCall(TSGetSolution(ts, &U));
  PetscCall(TSGetTime(ts, &t));
  PetscCall(TSGetPrevTime(ts, &tPrev));
  PetscCall(sim->history_.accept(U, t - tPrev));
  sim->pcReuse_.stepAccepted();
  PetscCall(NextStep(ts, sim));
  TSConvergedReason reason;
  PetscCall(TSGetConvergedReason(ts, &reason));
  if (reason != TS_CONVERGED_ITERATING) return 0;
  PetscCall(sim->pollStopSignal());
  if (sim->stopSignal_) PetscCall(TSSetConvergedReason(ts, TS_CONVERGED_USER));
  return 0;
}

// SIGTERM or SIGINT on any rank, into stopSignal_ on all.
PetscErrorCode Simulation::pollStopSignal() {
  int signo = (int)gStopSignal;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &signo, 1, MPI_INT, MPI_MAX, comm_));
  stopSignal_ = signo;
  return 0;
}

PetscErrorCode Simulation::NextStep(TS ts, Simulation *sim) {
  PetscReal t, tPrev;
  PetscCall(TSGetTime(ts, &t));
  PetscCall(TSGetPrevTime(ts, &tPrev));
  const double dt = t - tPrev; // the step just taken
  // Round-off left between t and the end time is no step of its own: a sliver step of 1e-13 s (left by
  // 14000 steps of 1e-4 s) puts 1e13 V on the diagonal of the transported fields beside the pressure
  // block, and no Newton solve reaches its tolerance on that matrix.
  if (sim->opt_.timeEnd - t < 1e-6 * std::max(dt, sim->opt_.timeStep)) {
    PetscCall(TSSetConvergedReason(ts, TS_CONVERGED_TIME));
    return 0;
  }
  const double remaining = sim->opt_.timeEnd - t; // this hook runs after TSAdapt: clip here
  TSAdapt adapt;
  TSAdaptType adaptType;
  PetscCall(TSGetAdapt(ts, &adapt));
  PetscCall(TSAdaptGetType(adapt, &adaptType));
  if (std::string(adaptType) != TSADAPTNONE) { // error control (-ts_adapt_type basic): its step, clipped
    PetscReal next;
    PetscCall(TSGetTimeStep(ts, &next));
    sim->plannedStep_ = next;
    PetscCall(TSSetTimeStep(ts, std::min(next, remaining)));
    return 0;
  }
  SNES snes;
  PetscInt newton;
  PetscCall(TSGetSNES(ts, &snes));
  PetscCall(SNESGetIterationNumber(snes, &newton)); // of the step's accepted solve
  const double newtonLimit = dt * NewtonStepLimit(sim->opt_.newtonTarget, newton);
  if (sim->opt_.cflMax <= 0) {
    // Fixed step: after a rejected step (TS retries at a quarter), grow back to the requested step by 20 % a
    // step.
    sim->plannedStep_ = std::min({sim->opt_.timeStep, 1.2 * dt, newtonLimit});
    PetscCall(TSSetTimeStep(ts, std::min(remaining, sim->plannedStep_)));
    return 0;
  }
  // The next step aims at the Courant number cflMax, growing at most 20 %.
  Vec U;
  PetscCall(TSGetSolution(ts, &U));
  const PetscScalar *u;
  double cfl = 0;
  double v[3] = {0, 0, 0};
  PetscCall(VecGetArrayRead(U, &u));
  for (PetscInt c = 0; c < sim->mesh_.numCells; ++c) {
    const PetscInt o = sim->assembler_->ownedIndex(c);
    if (o >= 0 && sim->physics_->transportVelocity(sim->mesh_.cells[c], &u[o], v))
      cfl = std::max(cfl, CellCourant(sim->opt_.courantMeasure, sim->mesh_, c, v, dt));
  }
  PetscCall(VecRestoreArrayRead(U, &u));
  double gcfl;
  PetscCallMPI(MPI_Allreduce(&cfl, &gcfl, 1, MPI_DOUBLE, MPI_MAX, sim->comm_));
  double next = dt * std::min(1.2, gcfl > 0 ? sim->opt_.cflMax / gcfl : 1.2);
  if (sim->opt_.timeStepMax > 0) next = std::min(next, sim->opt_.timeStepMax);
  sim->plannedStep_ = std::min(next, newtonLimit);
  PetscCall(TSSetTimeStep(ts, std::min(sim->plannedStep_, remaining)));
  return 0;
}

PetscErrorCode Simulation::Monitor(TS ts, PetscInt step, PetscReal time, Vec U, void *ctx) {
  auto *sim = static_cast<Simulation *>(ctx);
  PetscInt newton, krylov, rejected;
  PetscReal dt, tPrev;
  PetscCall(TSGetTimeStep(ts, &dt)); // by now the next step's
  PetscCall(TSGetPrevTime(ts, &tPrev));
  if (step > 0) dt = time - tPrev; // the step just taken
  PetscCall(TSGetSNESIterations(ts, &newton));
  PetscCall(TSGetKSPIterations(ts, &krylov));
  if (sim->simple_) krylov += sim->simple_->krylovIterations();
  krylov += sim->followerKrylov_;
  PetscCall(TSGetStepRejections(ts, &rejected)); // by the error control or a failed nonlinear solve
  TSConvergedReason reason;
  PetscCall(TSGetConvergedReason(ts, &reason));
  PetscCall(sim->record(step, time, dt, newton, krylov, rejected, reason != TS_CONVERGED_ITERATING, U));
  return 0;
}

// One row of series.csv and one progress line per accepted step; snapshots at the output interval.
// Iteration and rejection counts are totals since the start.
PetscErrorCode Simulation::record(PetscInt step, double time, double dt, PetscInt newton, PetscInt krylov,
                                  PetscInt rejected, bool stopped, Vec U) {
  std::vector<double> mon, globals;
  PetscCall(monitorValues(U, time, &mon));
  PetscCall(assembler_->globalValues(U, &globals));
  const std::vector<holdfast::Monitor> names = physics_->monitors();
  PetscLogDouble now;
  PetscCall(PetscTime(&now));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (step == restartStep_) { // the checkpoint's own row is in series.csv
    wallStart_ = now - restartWall_;
    lastWall_ = now;
    lastNewton_ = newton;
    lastKrylov_ = krylov;
    rejected_ = rejected;
    lastCheckpointWall_ = now;
    return reopenSeries(step);
  }
  if (step == 1) PetscCall(warnUnusedOptions()); // every solver has read its options by the first step's end
  const PetscInt dNewton = newton - lastNewton_, dKrylov = krylov - lastKrylov_;
  lastNewton_ = newton;
  lastKrylov_ = krylov;
  if (step == 0) {
    lastCheckpointWall_ = now;
    wallStart_ = now;
    const std::string path = opt_.outputDir + "/series.csv";
    int opened = 1;
    if (!rank) opened = (csv_ = fopen(path.c_str(), "w")) != nullptr;
    PetscCallMPI(MPI_Bcast(&opened, 1, MPI_INT, 0, comm_));
    PetscCheck(opened, comm_, PETSC_ERR_FILE_OPEN, "Cannot write %s", path.c_str());
    if (!rank) {
      fprintf(csv_, "step,time_s,dt_s,newton_its,krylov_its,rejected_steps,wall_s");
      for (const auto &m : names) fprintf(csv_, ",%s", m.name.c_str());
      for (const FieldInfo &f : physics_->layout().fields) // the global unknowns, by name
        for (int k = 0; k < f.components && f.global(); ++k)
          f.components > 1 ? fprintf(csv_, ",%s_%d", f.name.c_str(), k)
                           : fprintf(csv_, ",%s", f.name.c_str());
      fprintf(csv_, "\n");
    }
  }
  if (!rank && csv_) {
    fprintf(csv_, "%d,%.10g,%.6g,%d,%d,%d,%.4f", (int)step, time, dt, (int)dNewton, (int)dKrylov,
            (int)(rejected - rejected_), now - wallStart_);
    for (double v : mon) fprintf(csv_, ",%.12g", v);
    for (double v : globals) fprintf(csv_, ",%.12g", v);
    fprintf(csv_, "\n");
    fflush(csv_);
  }
  if (!opt_.quiet && step > 0) {
    PetscCall(PetscPrintf(comm_, "step %5d  t = %-10.5g s  dt = %-9.3g s  newton %2d  krylov %4d  %6.2f s",
                          (int)step, time, dt, (int)dNewton, (int)dKrylov, now - lastWall_));
    for (size_t m = 0; m < mon.size() && m < 4; ++m)
      PetscCall(PetscPrintf(comm_, "  %s %.6g", names[m].name.c_str(), mon[m]));
    PetscCall(PetscPrintf(comm_, "\n"));
  }
  rejected_ = rejected;
  lastWall_ = now;
  // A stop by signal writes a checkpoint, no snapshot: the restart's snapshots follow the uninterrupted
  // run's.
  const bool last = (time >= opt_.timeEnd * (1 - 1e-12) || stopped) && !stopSignal_;
  if (step == 0 || (opt_.outputInterval > 0 && time >= nextOutput_ - 1e-12 * opt_.timeEnd) || last) {
    PetscCall(writeSnapshot(U, time));
    while (opt_.outputInterval > 0 && nextOutput_ <= time + 1e-12 * opt_.timeEnd)
      nextOutput_ += opt_.outputInterval;
  }
  const bool due =
      step > 0 && ((opt_.checkpointInterval > 0 && time >= nextCheckpoint_ - 1e-12 * opt_.timeEnd) ||
                   (opt_.checkpointWall > 0 && now - lastCheckpointWall_ >= 60 * opt_.checkpointWall) ||
                   (last && (opt_.checkpointInterval > 0 || opt_.checkpointWall > 0)));
  if (stopSignal_ || due) PetscCall(writeCheckpoint(step, time, now, U));
  return 0;
}

// Cell CSV and HDF5 of U, and the XDMF series over all snapshots so far.
PetscErrorCode Simulation::writeSnapshot(Vec U, double time) {
  PetscCall(WriteSnapshot(mesh_, *physics_, *assembler_, U, time, snapshot_, opt_.outputDir));
  snapshots_.push_back({snapshot_++, time});
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (!rank) PetscCall(WriteXdmf(opt_.outputDir, snapshots_, mesh_.dim, !xdmfWarned_));
  xdmfWarned_ = true;
  return 0;
}

PetscErrorCode Simulation::run() {
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (!rank) {
    // mkdir -p
    std::string path;
    for (size_t i = 0; i <= opt_.outputDir.size(); ++i) {
      if (i == opt_.outputDir.size() || opt_.outputDir[i] == '/') {
        if (!path.empty()) mkdir(path.c_str(), 0755);
      }
      if (i < opt_.outputDir.size()) path += opt_.outputDir[i];
    }
  }
  PetscCallMPI(MPI_Barrier(comm_));
  // Over PETSc's handlers, which would end the run at once; theirs again after the solve.
  const auto previousTerm = std::signal(SIGTERM, OnStopSignal),
             previousInt = std::signal(SIGINT, OnStopSignal);
  if (opt_.ida)
    PetscCall(runIda());
  else
    PetscCall(TSSolve(ts_, U_));
  std::signal(SIGTERM, previousTerm);
  std::signal(SIGINT, previousInt);
  PetscCheck(
      !stopSignal_, comm_, PETSC_ERR_USER,
      "Stopped by signal %d. Continue with the same options and -holdfast_restart %s (output written so far "
      "is kept in %s)",
      stopSignal_, lastCheckpoint_.c_str(), opt_.outputDir.c_str());
  if (opt_.ida) return 0; // runIda reports its own failure
  TSConvergedReason reason;
  PetscCall(TSGetConvergedReason(ts_, &reason));
  SNESConvergedReason snesReason = SNES_CONVERGED_ITERATING;
  if (reason < 0) { // keep the last accepted state (TS restores it after a rejected step)
    SNES snes;
    PetscCall(TSGetSNES(ts_, &snes));
    PetscCall(SNESGetConvergedReason(snes, &snesReason));
    PetscReal t;
    PetscCall(TSGetTime(ts_, &t));
    PetscCall(writeSnapshot(U_, t));
  }
  PetscCheck(reason >= 0, comm_, PETSC_ERR_NOT_CONVERGED,
             "Time stepping failed: %s, last nonlinear solve %s (output written so far is kept in %s)",
             TSConvergedReasons[reason], SNESConvergedReasons[snesReason], opt_.outputDir.c_str());
  return 0;
}

} // namespace holdfast
