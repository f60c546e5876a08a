#pragma once
#include <petscdmplex.h>

namespace holdfast {

// Partitions the serial mesh *dm with METIS and distributes it (no overlap); *dm is replaced.
PetscErrorCode DistributeWithMetis(DM *dm);

} // namespace holdfast
