// The default solver's choices that depend on the scene: the compact Schur block where the Rhie-Chow
// coefficients are the step's, and under it the one-ring preconditioning matrix where transported fractions
// share the velocity's split (a free surface), not for a single phase, SIMPLE, a viscoplastic stress or IDA.
// Every default gives way to the user's own option.
#include "holdfast/SolverDefaults.hpp"
#include <gtest/gtest.h>
#include <string>

using namespace holdfast;

namespace {

Layout Flow(bool freeSurface, bool viscoplastic = false) {
  Layout L;
  L.add("velocity", 2, FieldRole::Velocity);
  L.add("pressure", 1, FieldRole::Pressure);
  if (freeSurface) L.add("water", 1, FieldRole::Fraction);
  L.viscoplastic = viscoplastic;
  return L;
}

// The options database after the defaults, from the user's options
std::string After(const Layout &L, bool stepOperator, const char *user, const char *name) {
  EXPECT_EQ(PetscOptionsClear(NULL), 0);
  EXPECT_EQ(PetscOptionsInsertString(NULL, user), 0);
  EXPECT_EQ(SetSolverDefaults(PETSC_COMM_WORLD, L, stepOperator), 0);
  char value[64] = "";
  PetscBool set;
  EXPECT_EQ(PetscOptionsGetString(NULL, NULL, name, value, sizeof value, &set), 0);
  return set ? value : "(unset)";
}

} // namespace

TEST(SolverDefaults, FreeSurfaceTakesTheOneRingBlocksUnderTheCompactSchurBlock) {
  const char *schur = "-pc_fieldsplit_schur_precondition", *stencil = "-holdfast_pc_stencil";
  EXPECT_EQ(After(Flow(true), true, "", schur), "user");
  EXPECT_EQ(After(Flow(true), true, "", stencil), "one-ring");
  EXPECT_EQ(After(Flow(false), true, "", schur), "user");
  EXPECT_EQ(After(Flow(false), true, "", stencil), "(unset)"); // the cavity's large steps need the ring
  EXPECT_EQ(After(Flow(true), true, "-holdfast_driver simple", stencil), "(unset)");
  EXPECT_EQ(After(Flow(true), true, "-holdfast_driver SIMPLE", stencil), "(unset)"); // as PETSc reads it
  EXPECT_EQ(After(Flow(true), true, "-pc_fieldsplit_schur_precondition USER", stencil), "one-ring");
  EXPECT_EQ(After(Flow(true, true), true, "", schur), "selfp");
  EXPECT_EQ(After(Flow(true, true), true, "", stencil), "(unset)");
  EXPECT_EQ(After(Flow(true), false, "", schur), "selfp"); // IDA
  EXPECT_EQ(After(Flow(true), false, "", stencil), "(unset)");
  EXPECT_EQ(After(Flow(true), true, "-pc_fieldsplit_schur_precondition selfp", stencil), "(unset)");
  EXPECT_EQ(After(Flow(true), true, "-holdfast_pc_stencil exact", stencil), "exact");
}
