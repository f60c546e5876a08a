#pragma once
// The distributed DMPlex and its finite-volume geometry. The mesh is distributed with an overlap of
// two face-neighbour rings, so that every owned cell's residual -- which reaches its neighbours'
// gradients -- and its exact Jacobian stencil are available locally.
#include "holdfast/Geometry.hpp"
#include <petscdmplex.h>
#include <string>
#include <vector>

namespace holdfast {

struct Mesh {
  DM dm = nullptr;
  int dim = 2;
  PetscInt numCells = 0; // local cells, owned and ghost
  PetscInt numOwned = 0, numGlobalCells = 0;
  std::vector<CellGeom> cells;
  std::vector<FaceGeom> faces;                       // faces touching an owned cell or a first-ring ghost
  std::vector<std::vector<int>> cellFaces;           // indices into faces, per cell (level <= 1 only)
  std::vector<int> level;                            // 0 owned, 1 face neighbour of an owned cell, 2 beyond
  std::vector<PetscInt> originalCell;                // per local cell: its number in the serial mesh
  std::vector<std::string> regions;                  // named regions (boundary and volume), same on all ranks
  double lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0}; // bounding box [m]
  double rotation = 0;      // -holdfast_mesh_rotation, counter-clockwise in the (x, y) plane [rad]
  PetscInt globalHost = -1; // on the first rank, the point whose section dofs are the global unknowns

  ~Mesh();
};

// Builds the mesh from -dm_plex_* options (box or Gmsh file), distributes it and computes geometry.
PetscErrorCode CreateMesh(MPI_Comm comm, Mesh *mesh);

} // namespace holdfast
