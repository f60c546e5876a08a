#include "holdfast/SolverDefaults.hpp"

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
  if (layout.fields.size() == 2) {
    PetscCall(SetDefault("-fieldsplit_velocity_ksp_type", "preonly"));
    PetscCall(SetDefault("-fieldsplit_velocity_pc_type", "hypre"));
    PetscCall(SetDefault("-fieldsplit_pressure_ksp_type", "preonly"));
    PetscCall(SetDefault("-fieldsplit_pressure_pc_type", "hypre"));
  } else {
    PetscCall(SetDefault("-pc_fieldsplit_0_fields", "0,2"));
    PetscCall(SetDefault("-pc_fieldsplit_1_fields", "1"));
    PetscCall(SetDefault("-fieldsplit_0_ksp_type", "preonly"));
    PetscCall(SetDefault("-fieldsplit_0_pc_type", "bjacobi"));
    PetscCall(SetDefault("-fieldsplit_1_ksp_type", "preonly"));
    PetscCall(SetDefault("-fieldsplit_1_pc_type", "hypre"));
  }
  return 0;
}

} // namespace holdfast
