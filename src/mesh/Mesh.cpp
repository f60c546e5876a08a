#include "holdfast/Mesh.hpp"
#include "holdfast/MetisPartition.hpp"
#include <algorithm>
#include <petscsf.h>
#include <cmath>
#include <cstdio>
#include <set>
#include <unistd.h>

namespace holdfast {

Mesh::~Mesh() {
  if (dm) DMDestroy(&dm);
}

namespace {

bool endsWith(const std::string &s, const std::string &suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A missing .msh is meshed from the .geo beside it (scenes keep only the .geo).
PetscErrorCode EnsureMeshFile(MPI_Comm comm, bool *fromFile) {
  char name[PETSC_MAX_PATH_LEN];
  PetscBool set;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-dm_plex_filename", name, sizeof name, &set));
  *fromFile = set;
  if (!set) return 0;
  std::string file(name);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  int ok = access(file.c_str(), R_OK) == 0;
  if (!ok && endsWith(file, ".msh")) {
    const std::string geo = file.substr(0, file.size() - 4) + ".geo";
    PetscCheck(access(geo.c_str(), R_OK) == 0, comm, PETSC_ERR_FILE_OPEN,
               "Mesh file %s does not exist, and there is no %s to mesh it from", file.c_str(), geo.c_str());
    // Mesh into a temporary file and rename on success, so an interrupted gmsh leaves no partial mesh.
    const std::string tmp = file + ".tmp.msh";
    const std::string cmd = "gmsh -v 1 -3 -format msh41 -o '" + tmp + "' '" + geo + "' > /dev/null";
    int status = 0;
    if (!rank) {
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "holdfast: meshing %s with gmsh\n", geo.c_str()));
      status = std::system(cmd.c_str()) == 0 && std::rename(tmp.c_str(), file.c_str()) == 0;
    }
    PetscCallMPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
    PetscCheck(status, comm, PETSC_ERR_LIB, "gmsh failed: %s", cmd.c_str());
    ok = access(file.c_str(), R_OK) == 0;
  }
  PetscCheck(ok, comm, PETSC_ERR_FILE_OPEN, "Mesh file %s does not exist", file.c_str());
  PetscBool has;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-dm_plex_gmsh_use_regions", &has));
  if (!has) PetscCall(PetscOptionsSetValue(NULL, "-dm_plex_gmsh_use_regions", "1"));
  return 0;
}

// Applies move(x) to the coordinates x of every local vertex (identically on every rank).
template <class Move> PetscErrorCode MapVertices(DM dm, Move move) {
  PetscInt dim, n;
  Vec coords;
  PetscScalar *x;
  PetscCall(DMGetCoordinateDim(dm, &dim));
  PetscCall(DMGetCoordinatesLocal(dm, &coords));
  PetscCall(VecGetLocalSize(coords, &n));
  PetscCall(VecGetArray(coords, &x));
  for (PetscInt i = 0; i < n; i += dim) move(&x[i]);
  PetscCall(VecRestoreArray(coords, &x));
  PetscCall(DMSetCoordinatesLocal(dm, coords));
  return 0;
}

// A vertex of the first rank that no other rank holds, to carry the global unknowns in the section: so
// the DM's vectors, field index sets and fieldsplit see them as one more named field, stored once.
// -1 where there is none (a mesh so small that the overlap covers all of the first rank's part).
PetscErrorCode FindGlobalHost(DM dm, PetscInt *host) {
  MPI_Comm comm = PetscObjectComm((PetscObject)dm);
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  *host = -1;
  PetscSF sf;
  PetscInt nroots, nleaves, vStart, vEnd;
  const PetscInt *ilocal;
  const PetscInt *degree;
  PetscCall(DMGetPointSF(dm, &sf));
  PetscCall(PetscSFGetGraph(sf, &nroots, &nleaves, &ilocal, NULL));
  PetscCall(DMPlexGetDepthStratum(dm, 0, &vStart, &vEnd));
  if (nroots >= 0) { // a distributed mesh: points shared with other ranks are roots with leaves, or leaves
    PetscCall(PetscSFComputeDegreeBegin(sf, &degree));
    PetscCall(PetscSFComputeDegreeEnd(sf, &degree));
  }
  if (rank == 0) {
    PetscInt pStart, pEnd;
    PetscCall(DMPlexGetChart(dm, &pStart, &pEnd));
    std::vector<char> shared(pEnd, 0); // leaves are any points of the chart, not only vertices
    for (PetscInt i = 0; i < nleaves; ++i) shared[ilocal ? ilocal[i] : i] = 1;
    for (PetscInt v = vStart; v < vEnd && *host < 0; ++v)
      if (!shared[v] && (nroots < 0 || degree[v] == 0)) *host = v;
  }
  return 0;
}

// Rotation of every vertex about the origin in the (x, y) plane, for tests of a mesh whose lines are not
// the coordinate axes (gravity off the mesh axes); the bounding box is taken again afterwards.
PetscErrorCode RotateMesh(DM dm, double degrees, Mesh *mesh) {
  if (degrees == 0) return 0;
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  mesh->rotation = a;
  const int dim = mesh->dim;
  PetscCall(MapVertices(dm, [c, s](PetscScalar *x) {
    const double x0 = x[0], y0 = x[1];
    x[0] = c * x0 - s * y0;
    x[1] = s * x0 + c * y0;
  }));
  PetscReal lo[3], hi[3];
  PetscCall(DMGetBoundingBox(dm, lo, hi));
  for (int k = 0; k < dim; ++k) {
    mesh->lower[k] = lo[k];
    mesh->upper[k] = hi[k];
  }
  return 0;
}

// Deterministic sinusoidal distortion of interior vertices (boundary vertices stay), for
// verification on non-orthogonal meshes. Applied after distribution; identical on every rank.
PetscErrorCode DistortMesh(DM dm, double amplitude, const double *lo, const double *hi) {
  if (amplitude == 0) return 0;
  PetscInt dim, nglobal, cStart, cEnd;
  PetscCall(DMGetDimension(dm, &dim));
  PetscCall(DMPlexGetHeightStratum(dm, 0, &cStart, &cEnd));
  // mean cell size from the global cell count
  PetscInt nloc = cEnd - cStart;
  PetscCallMPI(MPI_Allreduce(&nloc, &nglobal, 1, MPIU_INT, MPI_SUM, PetscObjectComm((PetscObject)dm)));
  double volume = 1;
  for (int k = 0; k < dim; ++k) volume *= hi[k] - lo[k];
  const double h = std::pow(volume / (double)nglobal, 1.0 / dim);
  PetscCall(MapVertices(dm, [&](PetscScalar *x) {
    double s = 1;
    for (int k = 0; k < dim; ++k) s *= std::sin(2 * M_PI * (x[k] - lo[k]) / (hi[k] - lo[k]));
    for (int k = 0; k < dim; ++k) x[k] += amplitude * h * s * (k % 2 ? -1.0 : 1.0);
  }));
  return 0;
}

// Region names: Gmsh physical names (labels made by -dm_plex_gmsh_use_regions), or for a box the
// six sides left/right (x), bottom/top (y in 2D, z in 3D) and front/back (y in 3D).
PetscErrorCode RegionNames(DM dm, bool fromFile, int dim, std::vector<std::string> *names) {
  names->clear();
  if (!fromFile) {
    if (dim == 2)
      *names = {"left", "right", "bottom", "top"};
    else
      *names = {"left", "right", "front", "back", "bottom", "top"};
    return 0;
  }
  static const std::set<std::string> builtin = {"depth",       "celltype",  "Cell Sets", "Face Sets",
                                                "Vertex Sets", "Edge Sets", "marker",    "ghost",
                                                "vtk",         "dim"};
  PetscInt nl;
  PetscCall(DMGetNumLabels(dm, &nl));
  for (PetscInt l = 0; l < nl; ++l) {
    const char *name;
    PetscCall(DMGetLabelName(dm, l, &name));
    if (!builtin.count(name)) names->push_back(name);
  }
  std::sort(names->begin(), names->end());
  return 0;
}

// The number of each point of dm in the serial mesh it was distributed from by the point SF migration
// (NULL: dm is the serial mesh). Cells come first in both charts, so a cell's number is its serial index.
PetscErrorCode OriginalPointNumbers(DM dm, PetscSF migration, std::vector<PetscInt> *original) {
  PetscInt pStart, pEnd;
  PetscCall(DMPlexGetChart(dm, &pStart, &pEnd));
  original->resize(pEnd - pStart);
  if (!migration) {
    for (PetscInt p = pStart; p < pEnd; ++p) (*original)[p - pStart] = p;
    return 0;
  }
  PetscInt nleaves;
  const PetscInt *ilocal;
  const PetscSFNode *iremote;
  PetscCall(PetscSFGetGraph(migration, NULL, &nleaves, &ilocal, &iremote));
  std::fill(original->begin(), original->end(), -1);
  for (PetscInt i = 0; i < nleaves; ++i) (*original)[(ilocal ? ilocal[i] : i) - pStart] = iremote[i].index;
  return 0;
}

// The first place on this rank where a check of the mesh failed; the verdict over all ranks.
struct FirstFailure {
  int found = 0;
  double at[3] = {0, 0, 0};
  void note(const double *x) {
    if (!found) std::copy(x, x + 3, at);
    found = 1;
  }
  PetscErrorCode anywhere(MPI_Comm comm, int *any) const {
    PetscCallMPI(MPI_Allreduce(&found, any, 1, MPI_INT, MPI_MAX, comm));
    return 0;
  }
};

PetscErrorCode BoxRegion(const double *xf, const double *lo, const double *hi, int dim, int *region) {
  const double tol = 1e-9;
  *region = -1;
  for (int k = 0; k < dim && *region < 0; ++k) {
    const double L = hi[k] - lo[k];
    // index into {left,right,(front,back),bottom,top}
    if (std::fabs(xf[k] - lo[k]) < tol * L)
      *region = 2 * k;
    else if (std::fabs(xf[k] - hi[k]) < tol * L)
      *region = 2 * k + 1;
  }
  return 0;
}

} // namespace

PetscErrorCode CreateMesh(MPI_Comm comm, Mesh *mesh) {
  bool fromFile;
  PetscCall(EnsureMeshFile(comm, &fromFile));
  // Box meshes are quadrilateral/hexahedral unless asked otherwise (Debian's PETSc has no simplex
  // generator; simplex meshes come from Gmsh).
  PetscBool simplexSet;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-dm_plex_simplex", &simplexSet));
  if (!simplexSet && !fromFile) PetscCall(PetscOptionsSetValue(NULL, "-dm_plex_simplex", "0"));
  // METIS by default: its partitions are the same in every run, and on two ranks the collapse and the cavity
  // scale at 1.03-1.08 and 0.92 with them, against 0.76 and 0.81 with PTScotch, whose partitions also vary
  // from run to run (docs/speed.md). A -petscpartitioner_type of the user's selects PETSc's.
  const char *partitioners[] = {"petsc", "metis"};
  PetscBool petscType;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-petscpartitioner_type", &petscType));
  PetscInt partitioner = petscType ? 0 : 1;
  PetscOptionsBegin(comm, NULL, "Mesh partitioning", "holdfast");
  PetscCall(PetscOptionsEList("-holdfast_partitioner",
                              "metis: METIS k-way on the cell graph (the default); petsc: PETSc's "
                              "-petscpartitioner_type (PTScotch by default; the default when that is given)",
                              NULL, partitioners, 2, partitioners[partitioner], &partitioner, NULL));
  PetscOptionsEnd();
  // Distributed below, keeping the migration SF: it numbers each cell as in the serial mesh, whatever the
  // partition, which a checkpoint needs to be read on another number of ranks.
  PetscCall(PetscOptionsSetValue(NULL, "-dm_distribute", "0"));
  if (!fromFile) { // PETSc takes a box of zero cells and fails far from the cause
    PetscInt faces[3] = {1, 1, 1}, nf = 3;
    PetscReal lower[3] = {0, 0, 0}, upper[3] = {1, 1, 1};
    PetscInt nl = 3, nu = 3;
    PetscBool facesSet, lowerSet, upperSet;
    PetscCall(PetscOptionsGetIntArray(NULL, NULL, "-dm_plex_box_faces", faces, &nf, &facesSet));
    PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-dm_plex_box_lower", lower, &nl, &lowerSet));
    PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-dm_plex_box_upper", upper, &nu, &upperSet));
    for (PetscInt k = 0; facesSet && k < nf; ++k)
      PetscCheck(faces[k] > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "-dm_plex_box_faces needs a positive number of cells in every direction, got %" PetscInt_FMT
                 " in direction %" PetscInt_FMT,
                 faces[k], k);
    const PetscInt n = std::max(lowerSet ? nl : 0, upperSet ? nu : 0);
    for (PetscInt k = 0; k < n; ++k) {
      const double lo = lowerSet && k < nl ? lower[k] : 0.0, hi = upperSet && k < nu ? upper[k] : 1.0;
      PetscCheck(std::isfinite(lo) && std::isfinite(hi) && hi > lo, comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "-dm_plex_box_upper must exceed -dm_plex_box_lower in every direction, finitely [m]; "
                 "direction %" PetscInt_FMT ": %g to %g",
                 k, lo, hi);
    }
  }
  DM dm;
  PetscCall(DMCreate(comm, &dm));
  mesh->dm = dm; // owned by the mesh from here on, so an error below leaks nothing
  PetscCall(DMSetType(dm, DMPLEX));
  PetscCall(DMSetBasicAdjacency(dm, PETSC_TRUE, PETSC_FALSE)); // finite-volume (face) adjacency
  PetscCall(DMSetFromOptions(dm));
  PetscInt serialCells;
  {
    PetscInt cStart, cEnd;
    PetscCall(DMPlexGetHeightStratum(dm, 0, &cStart, &cEnd));
    const PetscInt here = cEnd - cStart; // all on the first rank
    PetscCallMPI(MPI_Allreduce(&here, &serialCells, 1, MPIU_INT, MPI_MAX, comm));
  }
  PetscSF migration = NULL;
  if (partitioner == 1) {
    PetscCall(DistributeWithMetis(&dm, &migration));
  } else {
    PetscPartitioner part;
    PetscCall(DMPlexGetPartitioner(dm, &part));
    PetscCall(PetscPartitionerSetFromOptions(part));
    DM dist = NULL;
    PetscCall(DMPlexDistribute(dm, 0, &migration, &dist));
    if (dist) {
      PetscCall(DMDestroy(&dm));
      dm = dist;
    }
  }
  mesh->dm = dm;
  std::vector<PetscInt> original; // per point of dm: its number in the serial mesh
  PetscCall(OriginalPointNumbers(dm, migration, &original));
  PetscCall(PetscSFDestroy(&migration));
  PetscCall(DMSetBasicAdjacency(dm, PETSC_TRUE, PETSC_FALSE));
  PetscMPIInt size;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  if (size > 1) {
    PetscInt overlap;
    PetscCall(DMPlexGetOverlap(dm, &overlap));
    if (overlap < 2) {
      DM odm;
      PetscSF sfOverlap;
      PetscCall(DMPlexDistributeOverlap(dm, 2 - overlap, &sfOverlap, &odm));
      if (odm) {
        PetscInt pStart, pEnd;
        PetscCall(DMPlexGetChart(odm, &pStart, &pEnd));
        std::vector<PetscInt> moved(pEnd - pStart, -1);
        PetscCall(PetscSFBcastBegin(sfOverlap, MPIU_INT, original.data(), moved.data(), MPI_REPLACE));
        PetscCall(PetscSFBcastEnd(sfOverlap, MPIU_INT, original.data(), moved.data(), MPI_REPLACE));
        original.swap(moved);
        PetscCall(DMDestroy(&dm));
        dm = mesh->dm = odm;
      }
      PetscCall(PetscSFDestroy(&sfOverlap));
    }
  }
  PetscCall(DMSetBasicAdjacency(dm, PETSC_TRUE, PETSC_FALSE));
  PetscInt dim;
  PetscCall(DMGetDimension(dm, &dim));
  PetscCheck(dim == 2 || dim == 3, comm, PETSC_ERR_SUP, "holdfast runs 2D and 3D meshes, this one is %dD",
             (int)dim);
  mesh->dm = dm;
  mesh->dim = (int)dim;
  {
    PetscReal lo[3], hi[3];
    PetscCall(DMGetBoundingBox(dm, lo, hi));
    for (int k = 0; k < dim; ++k) {
      mesh->lower[k] = lo[k];
      mesh->upper[k] = hi[k];
    }
  }
  PetscReal distortion = 0, rotation = 0;
  PetscOptionsBegin(comm, NULL, "Mesh", "holdfast");
  PetscCall(PetscOptionsReal("-holdfast_mesh_distortion",
                             "Sinusoidal distortion of interior vertices, in mean cell sizes [-]", NULL,
                             distortion, &distortion, NULL));
  PetscCall(PetscOptionsReal("-holdfast_mesh_rotation",
                             "Rotation of the mesh about the origin in the (x, y) plane, counter-clockwise, "
                             "after any distortion [degrees]",
                             NULL, rotation, &rotation, NULL));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(distortion) && std::isfinite(rotation), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-holdfast_mesh_distortion and -holdfast_mesh_rotation must be finite");
  PetscCall(DistortMesh(dm, distortion, mesh->lower, mesh->upper));
  struct {
    double lower[3], upper[3];
  } box; // the box before the rotation, whose sides name the regions of a box mesh
  std::copy(mesh->lower, mesh->lower + 3, box.lower);
  std::copy(mesh->upper, mesh->upper + 3, box.upper);
  PetscCall(RotateMesh(dm, rotation, mesh));
  PetscCall(DMViewFromOptions(dm, NULL, "-holdfast_dm_view"));

  // Ownership and levels.
  PetscInt cStart, cEnd, fStart, fEnd;
  PetscCall(DMPlexGetHeightStratum(dm, 0, &cStart, &cEnd));
  PetscCall(DMPlexGetHeightStratum(dm, 1, &fStart, &fEnd));
  PetscCheck(cStart == 0, comm, PETSC_ERR_SUP, "Cells must be numbered first in the plex chart");
  const PetscInt nCells = cEnd - cStart;
  mesh->numCells = nCells;
  mesh->level.assign(nCells, 0);
  {
    PetscSF sf;
    PetscInt nleaves;
    const PetscInt *ilocal;
    PetscCall(DMGetPointSF(dm, &sf));
    PetscCall(PetscSFGetGraph(sf, NULL, &nleaves, &ilocal, NULL));
    for (PetscInt i = 0; i < nleaves; ++i) {
      const PetscInt p = ilocal ? ilocal[i] : i;
      if (p >= cStart && p < cEnd) mesh->level[p] = 2;
    }
  }
  mesh->numOwned = std::count(mesh->level.begin(), mesh->level.end(), 0);
  PetscCallMPI(MPI_Allreduce(&mesh->numOwned, &mesh->numGlobalCells, 1, MPIU_INT, MPI_SUM, comm));
  // first ring of ghosts
  for (PetscInt f = fStart; f < fEnd; ++f) {
    PetscInt ns;
    const PetscInt *supp;
    PetscCall(DMPlexGetSupportSize(dm, f, &ns));
    PetscCall(DMPlexGetSupport(dm, f, &supp));
    if (ns == 2) {
      if (mesh->level[supp[0]] == 0 && mesh->level[supp[1]] == 2) mesh->level[supp[1]] = 1;
      if (mesh->level[supp[1]] == 0 && mesh->level[supp[0]] == 2) mesh->level[supp[0]] = 1;
    }
  }

  mesh->originalCell.assign(original.begin(), original.begin() + nCells);
  {
    // Each serial cell owned once: a checkpoint scatters by these numbers.
    double sums[2] = {0, 0}, total[2];
    for (PetscInt c = 0; c < nCells; ++c)
      if (mesh->level[c] == 0) {
        sums[0] += 1;
        sums[1] += (double)mesh->originalCell[c];
      }
    PetscCallMPI(MPI_Allreduce(sums, total, 2, MPI_DOUBLE, MPI_SUM, comm));
    PetscCheck(total[0] == serialCells && total[1] == 0.5 * serialCells * (serialCells - 1.0), comm,
               PETSC_ERR_PLIB, "The owned cells do not number the serial mesh's cells once each");
  }
  for (PetscInt c = 0; c < nCells; ++c)
    PetscCheck(mesh->originalCell[c] >= 0 && mesh->originalCell[c] < serialCells, PETSC_COMM_SELF,
               PETSC_ERR_PLIB, "Cell %" PetscInt_FMT " has no number in the serial mesh", c);

  // Cell geometry. A degenerate cell (collapsed vertices) has no positive volume, and the finite-volume
  // fluxes divide by it. (PETSc's volume is unsigned: inverted cells are found with the faces below.)
  mesh->cells.resize(nCells);
  FirstFailure degenerate;
  for (PetscInt c = 0; c < nCells; ++c) {
    PetscReal vol, x[3] = {0, 0, 0};
    PetscCall(DMPlexComputeCellGeometryFVM(dm, c, &vol, x, NULL));
    for (int k = 0; k < dim; ++k) mesh->cells[c].x[k] = x[k];
    mesh->cells[c].volume = vol;
    if (!(vol > 0 && std::isfinite(vol))) degenerate.note(mesh->cells[c].x);
  }
  int anyDegenerate;
  PetscCall(degenerate.anywhere(comm, &anyDegenerate));
  PetscCheck(
      !anyDegenerate, comm, PETSC_ERR_ARG_WRONG,
      "The mesh has a degenerate cell (on some rank; here at (%g, %g, %g)): every cell needs a positive "
      "volume",
      degenerate.at[0], degenerate.at[1], degenerate.at[2]);

  PetscCall(RegionNames(dm, fromFile, (int)dim, &mesh->regions));
  std::vector<DMLabel> labels;
  for (const auto &r : mesh->regions) {
    DMLabel l = NULL;
    if (fromFile) PetscCall(DMGetLabel(dm, r.c_str(), &l));
    labels.push_back(l);
  }
  for (PetscInt c = 0; fromFile && c < nCells; ++c)
    for (size_t r = 0; r < labels.size() && mesh->cells[c].region < 0; ++r) {
      PetscInt v;
      PetscCall(DMLabelGetValue(labels[r], c, &v));
      if (v >= 0) mesh->cells[c].region = (int)r;
    }

  // Faces.
  FirstFailure unnamed; // a boundary face outside every named region
  mesh->cellFaces.assign(nCells, {});
  for (PetscInt f = fStart; f < fEnd; ++f) {
    PetscInt ns;
    const PetscInt *supp;
    PetscCall(DMPlexGetSupportSize(dm, f, &ns));
    PetscCall(DMPlexGetSupport(dm, f, &supp));
    if (ns == 0) continue;
    const bool needed = mesh->level[supp[0]] <= 1 || (ns == 2 && mesh->level[supp[1]] <= 1);
    if (!needed) continue;
    if (ns == 1 && mesh->level[supp[0]] == 2) continue; // cut at the edge of the overlap
    FaceGeom g;
    PetscReal area, x[3] = {0, 0, 0}, nrm[3] = {0, 0, 0};
    PetscCall(DMPlexComputeCellGeometryFVM(dm, f, &area, x, nrm));
    g.area = area;
    g.left = supp[0];
    g.right = ns == 2 ? supp[1] : -1;
    const CellGeom &L = mesh->cells[g.left];
    double nn = 0;
    for (int k = 0; k < dim; ++k) {
      g.x[k] = x[k];
      g.d[k] = (ns == 2 ? mesh->cells[g.right].x[k] : x[k]) - L.x[k];
      nn += nrm[k] * nrm[k];
    }
    nn = std::sqrt(nn);
    double dn = 0, d2 = 0, dl = 0;
    for (int k = 0; k < dim; ++k) {
      g.n[k] = nrm[k] / nn;
      dn += g.n[k] * g.d[k];
      d2 += g.d[k] * g.d[k];
      dl += (x[k] - L.x[k]) * g.d[k];
    }
    if (dn < 0)
      for (int k = 0; k < dim; ++k) g.n[k] = -g.n[k];
    g.dist = std::sqrt(d2);
    g.lambda = ns == 2 ? std::min(1.0, std::max(0.0, dl / d2)) : 1.0;
    if (ns == 1) {
      if (fromFile) {
        for (size_t r = 0; r < labels.size() && g.region < 0; ++r) {
          PetscInt v;
          PetscCall(DMLabelGetValue(labels[r], f, &v));
          if (v >= 0) g.region = (int)r;
        }
      } else { // the sides of the box as it was built, before any -holdfast_mesh_rotation
        double x[3] = {g.x[0], g.x[1], g.x[2]};
        const double c = std::cos(mesh->rotation), s = std::sin(mesh->rotation);
        x[0] = c * g.x[0] + s * g.x[1];
        x[1] = -s * g.x[0] + c * g.x[1];
        PetscCall(BoxRegion(x, box.lower, box.upper, (int)dim, &g.region));
      }
      if (g.region < 0) unnamed.note(g.x);
    }
    const int id = (int)mesh->faces.size();
    g.id = id;
    mesh->faces.push_back(g);
    for (PetscInt s = 0; s < ns; ++s)
      if (mesh->level[supp[s]] <= 1) mesh->cellFaces[supp[s]].push_back(id);
  }
  int anyUnnamed;
  PetscCall(unnamed.anywhere(comm, &anyUnnamed));
  PetscCheck(
      !anyUnnamed, comm, PETSC_ERR_ARG_WRONG,
      "A boundary face (on some rank; here at (%g, %g, %g)) belongs to no named boundary region; give every "
      "boundary a Gmsh physical name",
      unnamed.at[0], unnamed.at[1], unnamed.at[2]);
  // A tangled or inverted cell (vertices moved across a face) has its centre outside one of its faces.
  FirstFailure tangled;
  for (PetscInt c = 0; c < nCells; ++c) {
    CellGeom &cg = mesh->cells[c];
    for (int id : mesh->cellFaces[c]) {
      const FaceGeom &g = mesh->faces[id];
      double side = 0; // (x_f - x_c).n_out
      for (int k = 0; k < dim; ++k) side += (g.x[k] - cg.x[k]) * g.n[k] * (g.left == c ? 1 : -1);
      if (!(side > 0)) tangled.note(cg.x);
      double dk = 0;
      for (int k = 0; k < dim; ++k) dk += (g.x[k] - cg.x[k]) * (g.x[k] - cg.x[k]);
      const double dist = g.right >= 0 ? g.dist : std::sqrt(dk);
      cg.sumArea += g.area;
      cg.sumAreaOverDist += g.area / (g.right >= 0 ? dist : 2 * dist);
    }
  }
  int anyTangled;
  PetscCall(tangled.anywhere(comm, &anyTangled));
  PetscCheck(
      !anyTangled, comm, PETSC_ERR_ARG_WRONG,
      "The mesh has an inverted or tangled cell (on some rank; here the cell at (%g, %g, %g), whose centre "
      "lies outside one of its faces)%s",
      tangled.at[0], tangled.at[1], tangled.at[2],
      fromFile ? "" : ": -holdfast_mesh_distortion may be too large for this mesh");
  PetscCall(FindGlobalHost(dm, &mesh->globalHost));
  return 0;
}

} // namespace holdfast
