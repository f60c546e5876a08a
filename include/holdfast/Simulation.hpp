#pragma once
// A run of one scene: mesh, physics, layout, assembly, the time stepper, monitors and output.
#include "holdfast/Assembler.hpp"
#include "holdfast/Checkpoint.hpp"
#include "holdfast/CourantNumber.hpp"
#include "holdfast/FieldSets.hpp"
#include "holdfast/Mesh.hpp"
#include "holdfast/Physics.hpp"
#include "holdfast/PreconditionerReuse.hpp"
#include "holdfast/SecondOrderBackward.hpp"
#include "holdfast/SimpleSolver.hpp"
#include "holdfast/StepHistory.hpp"
#include "holdfast/StepPredictor.hpp"
#include <memory>
#include <petscts.h>
#include <string>
#include <vector>

namespace holdfast {

struct RunOptions {
  double timeEnd = 1.0;   // [s]
  double timeStep = 1e-3; // initial step [s]
  double timeStepMax = 0; // [s], 0: no limit
  double cflMax = 0;      // Courant cap of the adaptive step, 0: fixed step
  CourantMeasure courantMeasure = CourantMeasure::Speed;
  PetscInt newtonTarget = 0; // Newton iterations a step aims at (NewtonStepLimit), 0: none
  PetscInt maxSteps = 1000000;
  double outputInterval = 0; // simulated time between snapshots [s], 0: first and last only
  std::string outputDir = "out/run";
  bool quiet = false;
  double checkpointInterval = 0;         // simulated time between checkpoints [s], 0: none
  double checkpointWall = 0;             // wall time between checkpoints [min], 0: none
  std::string restart;                   // checkpoint to continue from
  bool ida = false;                      // SUNDIALS IDA instead of PETSc TS
  bool bdf2 = false;                     // holdfast's BDF2 on the TS implicit Euler step
  double idaRtol = 1e-4, idaAtol = 1e-4; // atol <= 1e-5 fails the start of the column collapse
};

class Simulation {
public:
  ~Simulation();
  PetscErrorCode setUp(MPI_Comm comm);
  PetscErrorCode run();

  // For tests and tools.
  Mesh &mesh() { return mesh_; }
  Physics &physics() { return *physics_; }
  Assembler &assembler() { return *assembler_; }
  TS ts() const { return ts_; }
  Vec solution() const { return U_; }
  const RunOptions &options() const { return opt_; }
  // L2 errors against the exact solution per field (pressure with its mean removed when gauged).
  PetscErrorCode errors(double time, std::vector<double> *err);
  // Global reductions of the physics' monitors.
  PetscErrorCode monitorValues(Vec U, double time, std::vector<double> *values);
  // fixedOperatorStep: see StepContext.
  PetscErrorCode evaluateResidual(double time, double dt, Vec U, Vec Udot, Vec F,
                                  double fixedOperatorStep = 0);
  // dF/dU + shift dF/dUdot into B (A assembled too when it is another matrix; either may be null), and the
  // followers' part into followers (Assembler::Part::Followers; optional). stepLength: the line search's
  // step to this iterate (StepContext).
  PetscErrorCode evaluateJacobian(double time, double dt, double shift, Vec U, Vec Udot, Mat A, Mat B,
                                  double fixedOperatorStep = 0, int nonlinearIteration = -1,
                                  Mat followers = nullptr, double stepLength = 1);
  // Are the follower fields solved after each step's Newton solve (-holdfast_followers after)?
  bool followersAfter() const { return followersAfter_; }

  static PetscErrorCode IFunction(TS, PetscReal, Vec, Vec, Vec, void *);
  static PetscErrorCode IJacobian(TS, PetscReal, Vec, Vec, PetscReal, Mat, Mat, void *);

private:
  PetscErrorCode setUpSection();
  PetscErrorCode setUpSolver();
  PetscErrorCode createMatrices();
  PetscErrorCode attachCompactSchur(SNES snes); // AttachCompactSchurPreconditioner, for the pressure
  PetscErrorCode chooseFollowers(bool monolithic);
  PetscErrorCode setUpFollowerSolve();
  PetscErrorCode solveFollowers(TS ts, double time, Vec X);
  static PetscErrorCode PostStage(TS, PetscReal, PetscInt, Vec *);
  PetscErrorCode excludeAlgebraicFromErrorTest();
  PetscErrorCode writeSnapshot(Vec U, double time);
  PetscErrorCode warnUnusedOptions() const;
  PetscErrorCode record(PetscInt step, double time, double dt, PetscInt newton, PetscInt krylov,
                        PetscInt rejected, bool stopped, Vec U);
  PetscErrorCode runIda(); // SUNDIALS IDA instead of PETSc TS (SimulationIda.cpp)
  PetscErrorCode restart();
  PetscErrorCode pollStopSignal();
  PetscErrorCode reopenSeries(PetscInt step);
  PetscErrorCode writeCheckpoint(PetscInt step, double time, double now, Vec U);
  static PetscErrorCode Monitor(TS, PetscInt, PetscReal, Vec, void *);
  static PetscErrorCode PostStep(TS);
  static PetscErrorCode NextStep(TS, Simulation *sim);
  PetscErrorCode setVariableBounds(SNES snes);
  static PetscErrorCode ProjectIntoBounds(SNESLineSearch, Vec, Vec, PetscBool *, void *);
  static PetscErrorCode PartitionedStep(SNESLineSearch, Vec, Vec, PetscBool *, void *);

  MPI_Comm comm_ = MPI_COMM_NULL;
  RunOptions opt_;
  Mesh mesh_;
  std::unique_ptr<Physics> physics_;
  std::unique_ptr<Assembler> assembler_;
  FieldSets fieldSets_;
  std::unique_ptr<SimpleSolver> simple_; // -holdfast_driver simple
  TS ts_ = nullptr;
  Vec U_ = nullptr;
  Mat J_ = nullptr;
  Mat P_ = nullptr;            // -holdfast_pc_stencil one-ring: the preconditioning matrix (null: J_)
  Mat compactSchur_ = nullptr; // the pressure's compact block (-pc_fieldsplit_schur_precondition user)
  // -holdfast_followers after: J_ and P_ are the leaders' (Assembler::Part::Leaders); the followers' entries,
  // their matrix on their own entries, and its linear solve (-followers_ksp_*).
  bool followersAfter_ = false;
  PetscInt linearStall_ = 100; // -holdfast_linear_stall_iterations
  IS followerIS_ = nullptr;
  Mat followerJ_ = nullptr, followerBlock_ = nullptr;
  KSP followerKsp_ = nullptr;
  PetscInt followerKrylov_ = 0; // the followers' Krylov iterations since the start
  FILE *csv_ = nullptr;
  int snapshot_ = 0;
  std::vector<std::pair<int, double>> snapshots_; // (index, time) of the snapshots written
  bool xdmfWarned_ = false; // WriteXdmf has warned of the snapshots not in the output directory
  double nextOutput_ = 0, wallStart_ = 0, lastWall_ = 0;
  double operatorStep_ = 0;      // StepContext::fixedOperatorStep of the TS callbacks (0: the step)
  double globalsRelaxation_ = 1; // partitioned coupling: the share of their Newton step the globals take
  PetscInt lastNewton_ = 0, lastKrylov_ = 0, rejected_ = 0;
  Checkpoint checkpoint_;
  StepHistory history_;                  // the last two accepted states (predictor, BDF2, checkpoints)
  StepPredictor predictor_;              // the first Newton iterate of a step (-holdfast_predictor)
  PreconditionerReuse pcReuse_;          // -holdfast_pc_reuse_its
  SecondOrderBackward bdf2_;             // -holdfast_integrator bdf2
  std::vector<std::string> checkpoints_; // written by this run, oldest first (the last two are kept)
  std::string lastCheckpoint_;
  double nextCheckpoint_ = 0, lastCheckpointWall_ = 0;
  // The next step as NextStep planned it, before the end time clipped it: a checkpoint at the end keeps it,
  // so a run extended to a later end continues with it, not with the end's sliver.
  double plannedStep_ = 0;
  PetscInt restartStep_ = -1; // the step a restart continues from (its row is in series.csv already)
  double restartWall_ = 0;    // wall time of the runs before the restart [s]
  int stopSignal_ = 0;        // SIGTERM or SIGINT received: checkpoint and stop
};

} // namespace holdfast
