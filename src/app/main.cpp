// holdfast: fully implicit, monolithic finite-volume solver for granular cargo in ship holds.
//   mpiexec -n 2 holdfast -options_file cases/dam-break/scene.opts [PETSc options]
#include "holdfast/Simulation.hpp"

static const char help[] =
    "holdfast: monolithic Newton-Krylov finite-volume solver (DMPlex, SNES, PCFIELDSPLIT).\n"
    "A scene is an options file: holdfast -options_file cases/<scene>/scene.opts\n"
    "Every holdfast option is listed below with its unit; PETSc's own (-ts_*, -snes_*, -ksp_*, -pc_*,\n"
    "-fieldsplit_<field>_*, -dm_plex_*) follow.\n\n";

int main(int argc, char **argv) {
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  {
    holdfast::Simulation sim;
    PetscCall(sim.setUp(PETSC_COMM_WORLD));
    PetscBool helpOnly;
    PetscCall(PetscOptionsHasHelp(NULL, &helpOnly));
    if (!helpOnly) PetscCall(sim.run());
  }
  PetscCall(PetscFinalize());
  return 0;
}
