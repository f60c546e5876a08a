#pragma once
// The preconditioner type -pc_type slsc for the pressure Schur complement S = A11 - A10 A00^-1 A01 of a
// collocated finite-volume discretisation: the least-squares commutator (Elman, Howle, Shadid, Shuttleworth
// and Tuminaro 2006) with D = diag(A00) as its scaling and the pressure-pressure block A11 of the
// Rhie-Chow interpolation as its stabilisation,
//   S^-1 ~ -P^-1 (A10 D^-1 A00 D^-1 A01 - A11) P^-1,   P ~ A11 - A10 D^-1 A01 (SIMPLE's matrix).
//
// SIMPLE's approximation S ~ P is exact only where the mass term dominates D, at small steps. At large
// steps D's viscous and convective parts make P a Laplacian scaled by h^2/mu where S is close to the
// cells' volumes over mu, and Krylov iterations grow with every mesh doubling. The commutator carries A00
// itself through the middle factor, so the viscous and convective scales cancel. Where A00 = D and P is the
// product it reduces to P^-1 exactly. Without the A11 term (plain LSC) the middle factor would not see the
// pressure's checkerboard modes, which the wide-stencil A10 and A01 annihilate and only A11 couples.
//
// P is the split's preconditioning matrix: the product itself with -pc_fieldsplit_schur_precondition selfp,
// or its compact approximation, the pressure-correction Laplacian, with user (CompactSchurPreconditioner).
// Used on the Schur split, -fieldsplit_pressure_pc_type slsc. Each application solves with P twice, so P must
// be regular: with the pressure level a multiplier (-flow_pressure_level mean) P is singular, and its
// null-space component, amplified twice, stalls the outer Krylov solve; pin the level instead.
//   -fieldsplit_pressure_slsc_ksp_type, -fieldsplit_pressure_slsc_pc_type   P's solver (default preonly,
//                                                                           hypre)
//   -fieldsplit_pressure_pc_slsc_wall_scale w   the velocities next to a wall weighted by w in the middle
//       factor's D^-1 (default 0.7; 1: unweighted), after Elman and Tuminaro's boundary-adjusted commutator.
//       P keeps D, so with w < 1 the square-couplings limit is no longer exact; the mass-dominated one is.
//       The wall rows are found from A00 where its mass term is small (large steps); where it is not,
//       none is weighted.
#include <petscksp.h>

namespace holdfast {

inline constexpr const char *PCSLSC = "slsc";

// Registers the type with PCRegister; called once, before the solvers read their options.
PetscErrorCode RegisterStabilisedLeastSquaresCommutator();

// The type reads its options when its split is first set up, after a run has begun; this checks them under
// prefix (e.g. "fieldsplit_pressure_") before it begins, where that prefix's -pc_type is slsc.
PetscErrorCode CheckStabilisedLeastSquaresCommutatorOptions(MPI_Comm comm, const char *prefix);

} // namespace holdfast
