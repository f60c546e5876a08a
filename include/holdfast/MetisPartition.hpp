#pragma once
#include <petscdmplex.h>

namespace holdfast {

// Partitions the serial mesh *dm with METIS and distributes it (no overlap); *dm is replaced. *migration:
// the distribution's point SF (NULL on one rank), as DMPlexDistribute gives it.
PetscErrorCode DistributeWithMetis(DM *dm, PetscSF *migration);

} // namespace holdfast
