#include "models/flow/BoundaryCondition.hpp"
#include <cstdio>

namespace holdfast {

PetscErrorCode ReadBoundaryConditions(MPI_Comm comm, const std::vector<std::string> &regions, int dim,
                                      bool exactVelocity, std::vector<BoundaryCondition> *bcs) {
  bcs->clear();
  { // every -bc_ option names a region
    char *all;
    PetscCall(PetscOptionsGetAll(NULL, &all));
    std::string known;
    for (const std::string &r : regions) known += " " + r;
    const std::string opts(all);
    PetscCall(PetscFree(all));
    for (size_t pos = opts.find("-bc_"); pos != std::string::npos; pos = opts.find("-bc_", pos + 1)) {
      if (pos > 0 && opts[pos - 1] != ' ') continue;
      const size_t end = opts.find(' ', pos);
      const std::string name = opts.substr(pos + 4, (end == std::string::npos ? opts.size() : end) - pos - 4);
      bool found = false;
      for (const std::string &r : regions)
        for (const char *suffix : {"_type", "_velocity", "_pressure", "_pressure_density", "_pressure_origin",
                                   "_water", "_total_pressure"})
          found = found || name == r + suffix;
      PetscCheck(
          found, comm, PETSC_ERR_ARG_WRONG,
          "Option -bc_%s names no boundary region of this mesh; regions:%s (options -bc_<region>_type, "
          "_velocity, _pressure, _pressure_density, _pressure_origin, _water, _total_pressure)",
          name.c_str(), known.c_str());
    }
  }
  for (const std::string &r : regions) {
    BoundaryCondition bc;
    bc.region = r;
    PetscInt kind = (PetscInt)BoundaryKind::Wall, nv = dim, no = dim;
    char opt[7][256];
    std::snprintf(opt[0], sizeof opt[0], "-bc_%s_type", r.c_str());
    std::snprintf(opt[1], sizeof opt[1], "-bc_%s_velocity", r.c_str());
    std::snprintf(opt[2], sizeof opt[2], "-bc_%s_pressure", r.c_str());
    std::snprintf(opt[3], sizeof opt[3], "-bc_%s_water", r.c_str());
    std::snprintf(opt[4], sizeof opt[4], "-bc_%s_pressure_density", r.c_str());
    std::snprintf(opt[5], sizeof opt[5], "-bc_%s_pressure_origin", r.c_str());
    std::snprintf(opt[6], sizeof opt[6], "-bc_%s_total_pressure", r.c_str());
    const std::string title = "Boundary conditions of region " + r;
    PetscBool total = PETSC_FALSE;
    PetscOptionsBegin(comm, NULL, title.c_str(), "holdfast");
    PetscCall(PetscOptionsEList(opt[0], "Boundary condition of this region", NULL, kBoundaryKindNames,
                                kNumBoundaryKinds, kBoundaryKindNames[kind], &kind, NULL));
    PetscCall(PetscOptionsRealArray(opt[1], "Wall or inlet velocity [m/s]", NULL, bc.velocity, &nv, NULL));
    PetscCall(PetscOptionsReal(opt[2], "Outlet pressure p_0 (at _pressure_origin) [Pa]", NULL, bc.pressure,
                               &bc.pressure, NULL));
    PetscCall(PetscOptionsReal(opt[4],
                               "Density of the fluid column beside the outlet: p = p_0 + rho g.(x - x_0), "
                               "0 for a uniform outlet pressure [kg/m^3]",
                               NULL, bc.pressureDensity, &bc.pressureDensity, NULL));
    PetscCall(PetscOptionsRealArray(opt[5], "Point x_0 where the outlet pressure is p_0 [m]", NULL,
                                    bc.pressureOrigin, &no, NULL));
    PetscCall(PetscOptionsReal(opt[3], "Water fraction of inflow [-]", NULL, bc.water, &bc.water, NULL));
    PetscCall(PetscOptionsBool(opt[6],
                               "Outlet: inflow enters at the outlet pressure less its dynamic pressure, "
                               "p - rho u_n^2 / 2 with the inflow's density (total pressure)",
                               NULL, total, &total, NULL));
    PetscOptionsEnd();
    bc.totalPressure = total;
    bc.kind = (BoundaryKind)kind;
    bc.exactVelocity = exactVelocity && (bc.kind == BoundaryKind::Wall || bc.kind == BoundaryKind::Inlet);
    PetscCheck(bc.water >= 0 && bc.water <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s must lie in [0, 1]",
               opt[3]);
    PetscCheck(!bc.totalPressure || bc.kind == BoundaryKind::Outlet, comm, PETSC_ERR_ARG_INCOMP,
               "%s applies to an outlet (-bc_%s_type outlet)", opt[6], r.c_str());
    PetscCheck(bc.pressureDensity >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "%s must not be negative [kg/m^3]",
               opt[4]);
    PetscCheck(no == dim || no == 0, comm, PETSC_ERR_ARG_SIZ, "%s needs %d coordinates [m]", opt[5],
               (int)dim);
    bcs->push_back(bc);
  }
  return 0;
}

} // namespace holdfast
