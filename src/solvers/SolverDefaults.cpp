#include "holdfast/SolverDefaults.hpp"
#include <string>

namespace holdfast {

namespace {
PetscErrorCode SetDefault(const char *name, const char *value) {
  PetscBool set;
  PetscCall(PetscOptionsHasName(NULL, NULL, name, &set));
  if (!set) PetscCall(PetscOptionsSetValue(NULL, name, value));
  return 0;
}
} // namespace

PetscErrorCode SetSolverDefaults(const Layout &layout) {
  PetscCall(SetDefault("-snes_type", "newtonls"));
  PetscCall(SetDefault("-ksp_type", "fgmres"));
  PetscCall(SetDefault("-ksp_rtol", "1e-6"));
  PetscCall(SetDefault("-ksp_max_it", "300")); // a stalled linear solve fails the step fast
  PetscCall(SetDefault("-ksp_gmres_restart", "100"));
  PetscBool pcSet;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-pc_type", &pcSet));
  if (pcSet) return 0;
  // Velocity-pressure Schur complement with the SIMPLE approximation A11 - A10 diag(A00)^-1 A01
  // (selfp), both blocks on BoomerAMG. With a free surface the water fraction joins the velocity
  // block, so the pressure Schur complement stays the only saddle-point split.
  PetscCall(SetDefault("-pc_type", "fieldsplit"));
  PetscCall(SetDefault("-pc_fieldsplit_type", "schur"));
  PetscCall(SetDefault("-pc_fieldsplit_schur_fact_type", "lower"));
  PetscCall(SetDefault("-pc_fieldsplit_schur_precondition", "selfp"));
  // A split of one field keeps the field's name (-fieldsplit_pressure_); the velocity+water split is "0".
  const char *momentum = layout.fields.size() == 2 ? "-fieldsplit_velocity_" : "-fieldsplit_0_";
  if (layout.fields.size() > 2) {
    PetscCall(SetDefault("-pc_fieldsplit_0_fields", "0,2"));
    PetscCall(SetDefault("-pc_fieldsplit_1_fields", "1"));
  }
  const std::string m(momentum);
  PetscCall(SetDefault((m + "ksp_type").c_str(), "preonly"));
  PetscCall(SetDefault((m + "pc_type").c_str(), layout.fields.size() == 2 ? "hypre" : "bjacobi"));
  PetscCall(SetDefault("-fieldsplit_pressure_ksp_type", "preonly"));
  PetscCall(SetDefault("-fieldsplit_pressure_pc_type", "hypre"));
  return 0;
}

} // namespace holdfast
