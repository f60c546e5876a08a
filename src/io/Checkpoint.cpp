#include "holdfast/Checkpoint.hpp"
#include <cstdio>
#include <petscviewerhdf5.h>

namespace holdfast {

Checkpoint::~Checkpoint() {
  VecScatterDestroy(&toSerial_);
  VecDestroy(&serial_);
}

PetscErrorCode Checkpoint::setUp(const Mesh &mesh, const Assembler &assembler, Vec U, int components,
                                 int globals) {
  comm_ = PetscObjectComm((PetscObject)U);
  cells_ = mesh.numGlobalCells;
  components_ = components;
  globals_ = globals;
  PetscInt rstart;
  PetscCall(VecGetOwnershipRange(U, &rstart, NULL));
  std::vector<PetscInt> from, to;
  for (PetscInt c = 0; c < mesh.numCells; ++c) {
    const PetscInt o = assembler.ownedIndex(c);
    if (o < 0) continue;
    for (int k = 0; k < components; ++k) {
      from.push_back(rstart + o + k);
      to.push_back(mesh.originalCell[c] * components + k);
    }
  }
  PetscCall(VecCreateMPI(comm_, PETSC_DECIDE, cells_ * components, &serial_));
  PetscCall(PetscObjectSetName((PetscObject)serial_, "cells"));
  IS isFrom, isTo;
  PetscCall(ISCreateGeneral(PETSC_COMM_SELF, (PetscInt)from.size(), from.data(), PETSC_COPY_VALUES, &isFrom));
  PetscCall(ISCreateGeneral(PETSC_COMM_SELF, (PetscInt)to.size(), to.data(), PETSC_COPY_VALUES, &isTo));
  PetscCall(VecScatterCreate(U, isFrom, serial_, isTo, &toSerial_));
  PetscCall(ISDestroy(&isFrom));
  PetscCall(ISDestroy(&isTo));
  return 0;
}

namespace {

// A small vector held on the first rank, for the global unknowns and the snapshot times.
PetscErrorCode SmallVec(MPI_Comm comm, const char *name, PetscInt n, Vec *v) {
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(VecCreateMPI(comm, rank ? 0 : n, n, v));
  PetscCall(PetscObjectSetName((PetscObject)*v, name));
  return 0;
}

PetscErrorCode WriteValues(PetscViewer viewer, MPI_Comm comm, const char *name,
                           const std::vector<double> &x) {
  Vec v;
  PetscCall(SmallVec(comm, name, (PetscInt)x.size(), &v));
  PetscScalar *a;
  PetscCall(VecGetArray(v, &a));
  PetscInt n;
  PetscCall(VecGetLocalSize(v, &n));
  for (PetscInt i = 0; i < n; ++i) a[i] = x[i];
  PetscCall(VecRestoreArray(v, &a));
  PetscCall(VecView(v, viewer));
  PetscCall(VecDestroy(&v));
  return 0;
}

PetscErrorCode ReadValues(PetscViewer viewer, MPI_Comm comm, const char *name, PetscInt n,
                          std::vector<double> *x) {
  Vec v;
  PetscCall(SmallVec(comm, name, n, &v));
  PetscCall(VecLoad(v, viewer));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  x->assign(n, 0.0);
  const PetscScalar *a;
  PetscCall(VecGetArrayRead(v, &a));
  if (!rank)
    for (PetscInt i = 0; i < n; ++i) (*x)[i] = a[i];
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscCallMPI(MPI_Bcast(x->data(), (int)n, MPI_DOUBLE, 0, comm));
  PetscCall(VecDestroy(&v));
  return 0;
}

} // namespace

PetscErrorCode Checkpoint::writeCells(PetscViewer viewer, const char *name, Vec U) {
  PetscCall(VecScatterBegin(toSerial_, U, serial_, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(toSerial_, U, serial_, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(PetscObjectSetName((PetscObject)serial_, name));
  PetscCall(VecView(serial_, viewer));
  return 0;
}

PetscErrorCode Checkpoint::readCells(PetscViewer viewer, const char *name, Vec U) {
  PetscCall(PetscObjectSetName((PetscObject)serial_, name));
  PetscCall(VecLoad(serial_, viewer));
  PetscCall(VecScatterBegin(toSerial_, serial_, U, INSERT_VALUES, SCATTER_REVERSE));
  PetscCall(VecScatterEnd(toSerial_, serial_, U, INSERT_VALUES, SCATTER_REVERSE));
  return 0;
}

PetscErrorCode Checkpoint::write(const std::string &path, Vec U, const std::vector<double> &G,
                                 const RunClock &clock, Vec previous, const std::vector<double> &Gprevious) {
  const std::string tmp = path + ".tmp";
  PetscViewer viewer;
  PetscCall(PetscViewerHDF5Open(comm_, tmp.c_str(), FILE_MODE_WRITE, &viewer));
  PetscCall(writeCells(viewer, "cells", U));
  const bool before = previous && clock.previousStep > 0;
  if (before) PetscCall(writeCells(viewer, "previous_cells", previous));
  std::vector<double> times;
  for (const auto &s : clock.snapshots) times.push_back(s.second);
  if (globals_ > 0) PetscCall(WriteValues(viewer, comm_, "globals", G));
  if (globals_ > 0 && before) PetscCall(WriteValues(viewer, comm_, "previous_globals", Gprevious));
  if (!times.empty()) PetscCall(WriteValues(viewer, comm_, "snapshot_times", times));
  const PetscInt ints[] = {clock.step, cells_, components_, globals_, (PetscInt)times.size()};
  const char *intNames[] = {"step", "cells", "components", "globals", "snapshots"};
  for (int i = 0; i < 5; ++i)
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", intNames[i], PETSC_INT, &ints[i]));
  const double reals[] = {clock.time, clock.nextStep, clock.nextOutput, clock.wall,
                          before ? clock.previousStep : 0.0};
  const char *realNames[] = {"time", "next_step", "next_output", "wall", "previous_step"};
  for (int i = 0; i < 5; ++i)
    PetscCall(PetscViewerHDF5WriteAttribute(viewer, "/", realNames[i], PETSC_DOUBLE, &reals[i]));
  PetscCall(PetscViewerDestroy(&viewer));
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  int ok = 1;
  if (!rank) ok = std::rename(tmp.c_str(), path.c_str()) == 0;
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm_));
  PetscCheck(ok, comm_, PETSC_ERR_FILE_WRITE, "Cannot rename %s to %s", tmp.c_str(), path.c_str());
  return 0;
}

PetscErrorCode Checkpoint::read(const std::string &path, Vec U, std::vector<double> *G, RunClock *clock,
                                Vec previous, std::vector<double> *Gprevious) {
  PetscBool exists;
  PetscCall(PetscTestFile(path.c_str(), 'r', &exists));
  PetscCheck(exists, comm_, PETSC_ERR_FILE_OPEN, "-holdfast_restart: cannot read the checkpoint %s",
             path.c_str());
  PetscViewer viewer;
  PetscCall(PetscViewerHDF5Open(comm_, path.c_str(), FILE_MODE_READ, &viewer));
  PetscInt ints[5];
  const char *intNames[] = {"step", "cells", "components", "globals", "snapshots"};
  for (int i = 0; i < 5; ++i) {
    PetscBool has;
    PetscCall(PetscViewerHDF5HasAttribute(viewer, "/", intNames[i], &has));
    PetscCheck(has, comm_, PETSC_ERR_FILE_UNEXPECTED, "%s is no holdfast checkpoint (no attribute %s)",
               path.c_str(), intNames[i]);
    PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", intNames[i], PETSC_INT, NULL, &ints[i]));
  }
  PetscCheck(ints[1] == cells_ && ints[2] == components_ && ints[3] == globals_, comm_, PETSC_ERR_ARG_INCOMP,
             "The checkpoint %s has %" PetscInt_FMT " cells of %" PetscInt_FMT " values and %" PetscInt_FMT
             " global unknowns; this run has %" PetscInt_FMT
             ", %d and %d: restart with the options of the run "
             "that wrote it",
             path.c_str(), ints[1], ints[2], ints[3], cells_, components_, globals_);
  double reals[5] = {0, 0, 0, 0, 0};
  const char *realNames[] = {"time", "next_step", "next_output", "wall", "previous_step"};
  for (int i = 0; i < 5; ++i) {
    PetscBool has = PETSC_TRUE;
    if (i == 4) PetscCall(PetscViewerHDF5HasAttribute(viewer, "/", realNames[i], &has)); // older files
    if (has)
      PetscCall(PetscViewerHDF5ReadAttribute(viewer, "/", realNames[i], PETSC_DOUBLE, NULL, &reals[i]));
  }
  PetscCall(readCells(viewer, "cells", U));
  G->assign(globals_, 0.0);
  if (globals_ > 0) PetscCall(ReadValues(viewer, comm_, "globals", globals_, G));
  const bool before = previous && reals[4] > 0;
  if (before) PetscCall(readCells(viewer, "previous_cells", previous));
  if (Gprevious) Gprevious->assign(globals_, 0.0);
  if (before && globals_ > 0 && Gprevious)
    PetscCall(ReadValues(viewer, comm_, "previous_globals", globals_, Gprevious));
  std::vector<double> times;
  if (ints[4] > 0) PetscCall(ReadValues(viewer, comm_, "snapshot_times", ints[4], &times));
  PetscCall(PetscViewerDestroy(&viewer));
  clock->step = ints[0];
  clock->time = reals[0];
  clock->nextStep = reals[1];
  clock->nextOutput = reals[2];
  clock->wall = reals[3];
  clock->previousStep = before ? reals[4] : 0.0;
  clock->snapshots.clear();
  for (size_t i = 0; i < times.size(); ++i) clock->snapshots.push_back({(int)i, times[i]});
  return 0;
}

} // namespace holdfast
