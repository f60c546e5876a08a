#pragma once
#include <petscsys.h>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {
// Writes dir/series.xmf over the snapshots (index, time) written so far (rank 0 only). Snapshots whose files
// are not in dir (a restart in another directory) are left out, with a warning when warnMissing.
PetscErrorCode WriteXdmf(const std::string &dir, const std::vector<std::pair<int, double>> &snapshots,
                         int dim, bool warnMissing);
} // namespace holdfast
