#include "holdfast/SolverDefaults.hpp"
#include "holdfast/StabilisedLeastSquaresCommutator.hpp"
#include <string>

namespace holdfast {

namespace {
PetscErrorCode SetDefault(const char *name, const char *value) {
  PetscBool set;
  PetscCall(PetscOptionsHasName(NULL, NULL, name, &set));
  if (set) return 0;
  PetscCall(PetscOptionsSetValue(NULL, name, value));
  // A query marks the option used: a default the scene's solver does not read is no unused user input.
  PetscCall(PetscOptionsHasName(NULL, NULL, name, &set));
  return 0;
}
} // namespace

PetscErrorCode SetSolverDefaults(MPI_Comm comm, const Layout &layout, bool stepOperator) {
  PetscCall(SetDefault("-snes_type", "newtonls"));
  PetscCall(SetDefault("-ksp_type", "fgmres"));
  PetscCall(SetDefault("-ksp_rtol", "1e-6"));
  // A stalled linear solve fails its step after -holdfast_linear_stall_iterations (LinearStallTest); the cap
  // is for the slow ones that still converge.
  PetscCall(SetDefault("-ksp_max_it", "1000"));
  PetscCall(SetDefault("-ksp_gmres_restart", "100"));
  // BoomerAMG's default hybrid Gauss-Seidel smoother diverges on the selfp pressure operator of a
  // free surface once the step passes ~2e-4 s (column collapse, 30x18); l1-scaled Jacobi does not.
  // The SIMPLE driver's pressure correction is the same kind of operator.
  const char *l1 = "l1scaled-Jacobi";
  const int ip = layout.find(FieldRole::Pressure);
  if (ip < 0) return 0; // no saddle point: PETSc's defaults
  PetscBool pcSet;
  PetscCall(PetscOptionsHasName(NULL, NULL, "-pc_type", &pcSet));
  // With global unknowns (fields after the cell fields), an outer Schur split puts them in a block of
  // their own, with the SIMPLE-like approximation of their Schur complement (a small dense matrix, LU);
  // the cell fields' split below is then nested, under the prefix -fieldsplit_0_.
  std::string cellFields, globalFields, pre = "-";
  int ncell = 0, nglobal = 0, lastGlobal = -1;
  for (size_t f = 0; f < layout.fields.size(); ++f) {
    std::string &list = layout.fields[f].global() ? globalFields : cellFields;
    list += (list.empty() ? "" : ",") + std::to_string(f);
    if (layout.fields[f].global()) {
      ++nglobal;
      lastGlobal = (int)f;
    } else
      ++ncell;
  }
  if (nglobal > 0) {
    if (pcSet) return 0; // the user's choice
    PetscCall(SetDefault("-pc_type", "fieldsplit"));
    PetscCall(SetDefault("-pc_fieldsplit_type", "schur"));
    PetscCall(SetDefault("-pc_fieldsplit_schur_fact_type", "full"));
    PetscCall(SetDefault("-pc_fieldsplit_schur_precondition", "selfp"));
    PetscCall(SetDefault("-pc_fieldsplit_0_fields", cellFields.c_str()));
    PetscCall(SetDefault("-pc_fieldsplit_1_fields", globalFields.c_str()));
    PetscCall(SetDefault("-fieldsplit_0_ksp_type", "preonly"));
    const std::string g = "-fieldsplit_" + (nglobal == 1 ? layout.fields[lastGlobal].name : "1") + "_";
    PetscCall(SetDefault((g + "ksp_type").c_str(), "preonly"));
    PetscCall(SetDefault((g + "pc_type").c_str(), "lu"));
    pre = "-fieldsplit_0_";
    pcSet = PETSC_FALSE;
  }
  const std::string pm = pre + "fieldsplit_" + layout.fields[ip].name + "_";
  PetscCall(SetDefault((pm + "pc_hypre_boomeramg_relax_type_all").c_str(), l1));
  // A multiplier's constraint (the mean pressure level) leaves the cell block singular without it, and
  // BoomerAMG's direct coarsest solve of a singular operator returns garbage that stalls the outer Krylov
  // solve (no reduction in 300 iterations on the cavity); smoothing there instead converges in ~22.
  if (nglobal > 0) PetscCall(SetDefault((pm + "pc_hypre_boomeramg_relax_type_coarse").c_str(), l1));
  PetscCall(SetDefault((pm + "slsc_pc_hypre_boomeramg_relax_type_all").c_str(), l1)); // -pc_type slsc's P
  // -pc_type slsc reads its options at the first solve, after the run has written its first output
  PetscCall(CheckStabilisedLeastSquaresCommutatorOptions(comm, pm.substr(1).c_str()));
  PetscCall(SetDefault("-simple_pressure_pc_hypre_boomeramg_relax_type_all", l1));
  if (pcSet) return 0; // the user's choice
  // Velocity-pressure Schur complement, both blocks on BoomerAMG. With a free surface the water fraction
  // joins the velocity block, so the pressure Schur complement stays the only saddle-point split.
  // Its preconditioning matrix is SIMPLE's pressure-correction Laplacian, the pressure's compact block
  // (user: CompactSchurPreconditioner), where the split is the outer one; nested under the globals' split
  // it exists only once the outer one is set up. There, with a viscoplastic stress, and where the Rhie-Chow
  // coefficients are not the step's (IDA), it is SIMPLE's product A11 - A10 diag(A00)^-1 A01 (selfp):
  // - a viscosity that jumps by orders of magnitude between neighbours, and a pressure-dependent one
  //   (Drucker-Prager: d(mu)/dp grad(v) in the momentum rows' pressure columns A01), are in the assembled
  //   product and not in the compact Laplacian, which then takes more Krylov iterations for the same time;
  // - the compact Laplacian approximates the product where A10 diag(A00)^-1 A01 cancels the Rhie-Chow
  //   reconstruction's part of A11, so where the Rhie-Chow coefficients are diag(A00)'s. Under IDA they are
  //   a fixed step's, and at its small first steps the linear solves fail (docs/speed.md).
  // Granular dam 60x20, 100 steps of 1e-3 s: Krylov 6506 (lower), 5818 (full), 5816 (upper) at equal
  // wall time, so the cheaper lower factorisation stays.
  PetscCall(SetDefault((pre + "pc_type").c_str(), "fieldsplit"));
  PetscCall(SetDefault((pre + "pc_fieldsplit_type").c_str(), "schur"));
  PetscCall(SetDefault((pre + "pc_fieldsplit_schur_fact_type").c_str(), "lower"));
  PetscCall(SetDefault((pre + "pc_fieldsplit_schur_precondition").c_str(),
                       nglobal || layout.viscoplastic || !stepOperator ? "selfp" : "user"));
  // Two splits: the pressure, and every other cell field together (a single velocity field keeps its
  // name, a group of fields is split "0"). A split of one field keeps the field's name: -fieldsplit_<name>_.
  std::string others;
  for (size_t f = 0; f < layout.fields.size(); ++f)
    if ((int)f != ip && !layout.fields[f].global()) others += (others.empty() ? "" : ",") + std::to_string(f);
  const bool grouped = ncell > 2;
  // With transported fractions in the velocity's split, under the compact block, the splits' blocks come
  // from the one-ring preconditioning matrix while the Krylov operator stays the exact Jacobian: their ILU
  // and their extraction cost about half, for a few more Krylov iterations and the same Newton iterations.
  // Those scenes' steps keep to a Courant number of about 1, where the mass matrix outweighs the second
  // ring's convection. The near-steady cavity's steps of Courant number ~100 need that ring: there the
  // one-ring blocks take 5-9 times the Krylov iterations (docs/speed.md). SIMPLE takes its blocks from the
  // preconditioning matrix, so under it the matrix stays exact. (PETSc reads both choices in any case.)
  char schurPre[32] = "", driver[32] = "";
  PetscCall(PetscOptionsGetString(NULL, NULL, (pre + "pc_fieldsplit_schur_precondition").c_str(), schurPre,
                                  sizeof(schurPre), NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-holdfast_driver", driver, sizeof(driver), NULL));
  PetscBool user, simple;
  PetscCall(PetscStrcasecmp(schurPre, "user", &user));
  PetscCall(PetscStrcasecmp(driver, "simple", &simple));
  if (grouped && user && !simple) PetscCall(SetDefault("-holdfast_pc_stencil", "one-ring"));
  if (grouped) {
    PetscCall(SetDefault((pre + "pc_fieldsplit_0_fields").c_str(), others.c_str()));
    PetscCall(SetDefault((pre + "pc_fieldsplit_1_fields").c_str(), std::to_string(ip).c_str()));
  }
  const std::string m =
      pre + (grouped ? "fieldsplit_0_" : "fieldsplit_" + layout.fields[ip == 0 ? 1 : 0].name + "_");
  PetscCall(SetDefault((m + "ksp_type").c_str(), "preonly"));
  // AMG for a vector Laplacian-like block; block Jacobi/ILU once transported fractions join it.
  PetscCall(SetDefault((m + "pc_type").c_str(), grouped ? "bjacobi" : "hypre"));
  PetscCall(SetDefault((pm + "ksp_type").c_str(), "preonly"));
  PetscCall(SetDefault((pm + "pc_type").c_str(), "hypre"));
  return 0;
}

} // namespace holdfast
