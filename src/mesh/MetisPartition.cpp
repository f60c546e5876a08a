// METIS as a DMPlex partitioner. Debian's PETSc has no ParMETIS, so the serial mesh (all cells on
// rank 0, as a box or Gmsh mesh starts) is partitioned by METIS_PartGraphKway on the cell graph
// from DMPlexCreatePartitionerGraph, and the result is handed to DMPlexDistribute through a shell
// partitioner.
#include "holdfast/MetisPartition.hpp"
#include <metis.h>
#include <vector>

namespace holdfast {

PetscErrorCode DistributeWithMetis(DM *dm, PetscSF *migration) {
  MPI_Comm comm = PetscObjectComm((PetscObject)*dm);
  *migration = NULL;
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  if (size == 1) return 0;
  PetscInt nv, *offsets, *adjacency;
  IS numbering;
  PetscCall(DMPlexCreatePartitionerGraph(*dm, 0, &nv, &offsets, &adjacency, &numbering));
  PetscInt counts[2] = {nv, nv}, sums[2];
  PetscCallMPI(MPI_Allreduce(&counts[0], &sums[0], 1, MPIU_INT, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&counts[1], &sums[1], 1, MPIU_INT, MPI_MAX, comm));
  PetscCheck(sums[0] == sums[1], comm, PETSC_ERR_SUP,
             "-holdfast_partitioner metis partitions a serial mesh; this one is already distributed");
  std::vector<PetscInt> sizes(size, 0), points;
  int status = METIS_OK;
  if (nv > 0) {
    std::vector<idx_t> xadj(offsets, offsets + nv + 1), adjncy(adjacency, adjacency + offsets[nv]),
        part(nv, 0);
    idx_t nvtxs = (idx_t)nv, ncon = 1, nparts = size, cut;
    idx_t opts[METIS_NOPTIONS];
    METIS_SetDefaultOptions(opts);
    opts[METIS_OPTION_SEED] = 1; // the same partition on every run
    status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), NULL, NULL, NULL, &nparts, NULL,
                                 NULL, opts, &cut, part.data());
    PetscInt cStart;
    PetscCall(DMPlexGetHeightStratum(*dm, 0, &cStart, NULL));
    for (idx_t c = 0; c < nvtxs; ++c) ++sizes[part[c]];
    std::vector<PetscInt> next(size, 0); // counting sort of the cells by partition
    for (PetscMPIInt p = 1; p < size; ++p) next[p] = next[p - 1] + sizes[p - 1];
    points.resize(nvtxs);
    for (idx_t c = 0; c < nvtxs; ++c) points[next[part[c]]++] = cStart + c;
  }
  PetscCall(PetscFree(offsets));
  PetscCall(PetscFree(adjacency));
  PetscCall(ISDestroy(&numbering));
  PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  PetscCheck(status == METIS_OK, comm, PETSC_ERR_LIB, "METIS_PartGraphKway failed (status %d)", status);
  PetscPartitioner part;
  PetscCall(DMPlexGetPartitioner(*dm, &part));
  PetscCall(PetscPartitionerSetType(part, PETSCPARTITIONERSHELL));
  PetscCall(PetscPartitionerShellSetPartition(part, size, sizes.data(), points.data()));
  DM dist = NULL;
  PetscCall(DMPlexDistribute(*dm, 0, migration, &dist));
  if (dist) {
    PetscCall(DMDestroy(dm));
    *dm = dist;
  }
  return 0;
}

} // namespace holdfast
