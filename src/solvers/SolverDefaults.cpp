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
  // BoomerAMG's default hybrid Gauss-Seidel smoother diverges on the selfp pressure operator of a
  // free surface once the step passes ~2e-4 s (column collapse, 30x18); l1-scaled Jacobi does not.
  // The SIMPLE driver's pressure correction is the same kind of operator.
  const char *l1 = "l1scaled-Jacobi";
  PetscCall(SetDefault("-fieldsplit_pressure_pc_hypre_boomeramg_relax_type_all", l1));
  PetscCall(SetDefault("-simple_pressure_pc_hypre_boomeramg_relax_type_all", l1));
  PetscBool pcSet;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-pc_type", &pcSet));
  const int ip = layout.indexOf("pressure");
  if (pcSet || ip < 0) return 0; // the user's choice, or no saddle point: PETSc's defaults
  // Velocity-pressure Schur complement with the SIMPLE approximation A11 - A10 diag(A00)^-1 A01
  // (selfp), both blocks on BoomerAMG. With a free surface the water fraction joins the velocity
  // block, so the pressure Schur complement stays the only saddle-point split.
  // A pressure-dependent viscosity (Drucker-Prager soil) adds d(mu)/dp grad(v) to the momentum rows'
  // pressure columns A01: selfp builds S from the assembled A01, so S carries that coupling too.
  // Granular dam 60x20, 100 steps of 1e-3 s: Krylov 6506 (lower), 5818 (full), 5816 (upper) at equal
  // wall time, so the cheaper lower factorisation stays.
  PetscCall(SetDefault("-pc_type", "fieldsplit"));
  PetscCall(SetDefault("-pc_fieldsplit_type", "schur"));
  PetscCall(SetDefault("-pc_fieldsplit_schur_fact_type", "lower"));
  PetscCall(SetDefault("-pc_fieldsplit_schur_precondition", "selfp"));
  // Two splits: pressure, and every other field together ("velocity" alone keeps its name, a
  // group of fields is split "0"). A split of one field keeps the field's name: -fieldsplit_pressure_.
  std::string others;
  for (size_t f = 0; f < layout.fields.size(); ++f)
    if ((int)f != ip) others += (others.empty() ? "" : ",") + std::to_string(f);
  const bool grouped = layout.fields.size() > 2;
  if (grouped) {
    PetscCall(SetDefault("-pc_fieldsplit_0_fields", others.c_str()));
    PetscCall(SetDefault("-pc_fieldsplit_1_fields", std::to_string(ip).c_str()));
  }
  const std::string m =
      grouped ? "-fieldsplit_0_" : "-fieldsplit_" + layout.fields[ip == 0 ? 1 : 0].name + "_";
  PetscCall(SetDefault((m + "ksp_type").c_str(), "preonly"));
  // AMG for a vector Laplacian-like block; block Jacobi/ILU once transported fractions join it.
  PetscCall(SetDefault((m + "pc_type").c_str(), grouped ? "bjacobi" : "hypre"));
  PetscCall(SetDefault("-fieldsplit_pressure_ksp_type", "preonly"));
  PetscCall(SetDefault("-fieldsplit_pressure_pc_type", "hypre"));
  return 0;
}

} // namespace holdfast
