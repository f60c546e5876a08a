#pragma once
#include "holdfast/Assembler.hpp"
#include "holdfast/Mesh.hpp"
#include "holdfast/Physics.hpp"
#include <string>

namespace holdfast {
// One snapshot: cells.NNNN.csv (centroid, volume, every field and the physics' derived fields;
// gathered on rank 0, for scripts and plots) and state.NNNN.h5 with its .xmf for ParaView.
PetscErrorCode WriteSnapshot(const Mesh &mesh, const Physics &physics, Assembler &assembler, Vec U,
                             double time, int index, const std::string &dir);
} // namespace holdfast
