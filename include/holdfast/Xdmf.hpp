#pragma once
#include <petscsys.h>
#include <string>
#include <utility>
#include <vector>

namespace holdfast {
// Writes dir/series.xmf over the snapshots (index, time) written so far (rank 0 only).
PetscErrorCode WriteXdmf(const std::string &dir, const std::vector<std::pair<int, double>> &snapshots,
                         int dim);
} // namespace holdfast
