#pragma once
// Checkpoints: what a run needs to continue. The cell state is stored in the serial mesh's cell order
// (Mesh::originalCell), so a checkpoint written on one number of ranks is read on any other. Written to a
// temporary file and renamed, so a file of that name is always complete.
#include "holdfast/Assembler.hpp"
#include "holdfast/Mesh.hpp"
#include <string>
#include <utility>
#include <vector>

namespace holdfast {

// The run's clocks and counters at the checkpoint.
struct RunClock {
  double time = 0;         // [s]
  double nextStep = 0;     // the step the integrator takes next [s]
  double nextOutput = 0;   // time of the next snapshot [s]
  double wall = 0;         // wall time of the run so far, all restarts included [s]
  double previousStep = 0; // the step from the state before to this one, 0 without that state [s]
  PetscInt step = 0;
  std::vector<std::pair<int, double>> snapshots; // (index, time) of the snapshots written so far
};

class Checkpoint {
public:
  ~Checkpoint();
  // components: per cell; globals: the global unknowns.
  PetscErrorCode setUp(const Mesh &mesh, const Assembler &assembler, Vec U, int components, int globals);
  // previous (may be null), Gprevious: the state before U, which the step predictor extrapolates from.
  PetscErrorCode write(const std::string &path, Vec U, const std::vector<double> &G, const RunClock &clock,
                       Vec previous = nullptr, const std::vector<double> &Gprevious = {});
  // Fills the cell state of U and G from path; checks that the file is of this mesh and layout. previous
  // and Gprevious are filled when the file has the state before (clock->previousStep > 0).
  PetscErrorCode read(const std::string &path, Vec U, std::vector<double> *G, RunClock *clock,
                      Vec previous = nullptr, std::vector<double> *Gprevious = nullptr);

private:
  PetscErrorCode writeCells(PetscViewer viewer, const char *name, Vec U);
  PetscErrorCode readCells(PetscViewer viewer, const char *name, Vec U);
  MPI_Comm comm_ = MPI_COMM_NULL;
  Vec serial_ = nullptr; // the cell state in the serial mesh's order, spread evenly over the ranks
  VecScatter toSerial_ = nullptr;
  PetscInt cells_ = 0;
  int components_ = 0, globals_ = 0;
};

} // namespace holdfast
