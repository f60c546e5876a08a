// XDMF descriptions of the HDF5 snapshots, so ParaView opens a run as one time series
// (out/<scene>/series.xmf). Shapes are read back from the files PETSc wrote.
#include "holdfast/Xdmf.hpp"
#include <cstdio>
#include <hdf5.h>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace holdfast {

namespace {

struct Dataset {
  std::string path;
  hsize_t dims[2] = {0, 0};
};

herr_t collect(hid_t group, const char *name, const H5L_info_t *, void *data) {
  auto *out = static_cast<std::vector<Dataset> *>(data);
  hid_t d = H5Dopen2(group, name, H5P_DEFAULT);
  if (d < 0) return 0;
  hid_t sp = H5Dget_space(d);
  Dataset ds;
  ds.path = std::string("/cell_fields/") + name;
  const int nd = H5Sget_simple_extent_ndims(sp);
  hsize_t dims[2] = {0, 0};
  if (nd <= 2) H5Sget_simple_extent_dims(sp, dims, NULL);
  ds.dims[0] = dims[0];
  ds.dims[1] = nd == 2 ? dims[1] : 0; // 0: a scalar per cell
  out->push_back(ds);
  H5Sclose(sp);
  H5Dclose(d);
  return 0;
}

bool dims2(hid_t f, const char *path, hsize_t *dims) {
  hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  if (d < 0) return false;
  hid_t sp = H5Dget_space(d);
  dims[1] = 1;
  H5Sget_simple_extent_dims(sp, dims, NULL);
  H5Sclose(sp);
  H5Dclose(d);
  return true;
}

const char *topologyName(int dim, hsize_t nodes) {
  if (dim == 2) return nodes == 3 ? "Triangle" : "Quadrilateral";
  return nodes == 4 ? "Tetrahedron" : nodes == 6 ? "Wedge" : "Hexahedron";
}

} // namespace

PetscErrorCode WriteXdmf(const std::string &dir, const std::vector<std::pair<int, double>> &snapshots,
                         int dim, bool warnMissing) {
  const std::string path = dir + "/series.xmf";
  FILE *fp = fopen(path.c_str(), "w");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot write %s", path.c_str());
  fprintf(fp, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
              "<Grid Name=\"holdfast\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  std::vector<std::string> missing; // snapshots of the run that are not in dir
  for (const auto &[index, time] : snapshots) {
    char h5[64];
    std::snprintf(h5, sizeof h5, "state.%04d.h5", index);
    const std::string file = dir + "/" + h5;
    struct stat st;
    if (stat(file.c_str(), &st) != 0) { // a restart in a directory holding the checkpoint but not the run
      missing.push_back(h5);
      continue;
    }
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) fclose(fp);
    PetscCheck(f >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "Cannot read %s", file.c_str());
    hsize_t cells[2], verts[2];
    PetscCheck(dims2(f, "/viz/topology/cells", cells) && dims2(f, "/geometry/vertices", verts),
               PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "%s lacks the viz topology", file.c_str());
    std::vector<Dataset> fields;
    hid_t g = H5Gopen2(f, "/cell_fields", H5P_DEFAULT);
    if (g >= 0) {
      H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, &fields);
      H5Gclose(g);
    }
    H5Fclose(f);
    fprintf(fp, "<Grid Name=\"step\" GridType=\"Uniform\">\n<Time Value=\"%.10g\"/>\n", time);
    fprintf(fp,
            "<Topology TopologyType=\"%s\" NumberOfElements=\"%llu\">\n"
            "<DataItem Format=\"HDF\" Dimensions=\"%llu %llu\" "
            "NumberType=\"Int\">%s:/viz/topology/cells</DataItem>\n"
            "</Topology>\n",
            topologyName(dim, cells[1]), (unsigned long long)cells[0], (unsigned long long)cells[0],
            (unsigned long long)cells[1], h5);
    fprintf(fp,
            "<Geometry GeometryType=\"%s\">\n<DataItem Format=\"HDF\" Dimensions=\"%llu "
            "%llu\">%s:/geometry/vertices"
            "</DataItem>\n</Geometry>\n",
            dim == 2 ? "XY" : "XYZ", (unsigned long long)verts[0], (unsigned long long)verts[1], h5);
    for (const Dataset &d : fields) {
      const char *name = d.path.c_str() + std::string("/cell_fields/state_").size();
      char shape[64];
      if (d.dims[1])
        std::snprintf(shape, sizeof shape, "%llu %llu", (unsigned long long)d.dims[0],
                      (unsigned long long)d.dims[1]);
      else
        std::snprintf(shape, sizeof shape, "%llu", (unsigned long long)d.dims[0]);
      fprintf(fp,
              "<Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Cell\">\n"
              "<DataItem Format=\"HDF\" Dimensions=\"%s\">%s:%s</DataItem>\n</Attribute>\n",
              name, d.dims[1] ? "Vector" : "Scalar", shape, h5, d.path.c_str());
    }
    fprintf(fp, "</Grid>\n");
  }
  fprintf(fp, "</Grid>\n</Domain>\n</Xdmf>\n");
  fclose(fp);
  if (warnMissing && !missing.empty())
    PetscCall(
        PetscPrintf(PETSC_COMM_SELF,
                    "holdfast: warning: %s lists %zu of the run's snapshots; %s and %zu more are not in %s "
                    "(a restart in another directory)\n",
                    path.c_str(), snapshots.size() - missing.size(), missing.front().c_str(),
                    missing.size() - 1, dir.c_str()));
  return 0;
}

} // namespace holdfast
