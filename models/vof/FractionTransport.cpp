#include "models/vof/FractionTransport.hpp"

namespace holdfast {

PetscErrorCode FractionTransport::create(MPI_Comm comm, const std::string &name, Layout *layout,
                                         const MixtureProperties *mix, const PorousMedium *porous,
                                         std::unique_ptr<FlowTerm> *term) {
  auto t = std::make_unique<FractionTransport>();
  PetscInt scheme = (PetscInt)t->scheme_.scheme;
  PetscOptionsBegin(comm, NULL, "Transport of the phase fraction", "holdfast");
  PetscCall(PetscOptionsEList("-vof_scheme", "Face value of the water fraction", NULL, kFractionSchemeNames,
                              3, kFractionSchemeNames[scheme], &scheme, NULL));
  PetscCall(PetscOptionsReal("-vof_hric_angle_exponent", "HRIC angle-blend exponent C_theta [-]", NULL,
                             t->scheme_.angleExponent, &t->scheme_.angleExponent, NULL));
  PetscCall(
      PetscOptionsReal("-vof_hric_smoothing",
                       "Width of HRIC's rounded corners in the normalised donor value, 0 for sharp corners "
                       "(smooth ones keep Newton's derivative two-sided where iterates are clipped) [-]",
                       NULL, t->scheme_.smoothing, &t->scheme_.smoothing, NULL));
  PetscOptionsEnd();
  PetscCheck(t->scheme_.angleExponent >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-vof_hric_angle_exponent must be >= 0");
  PetscCheck(t->scheme_.smoothing >= 0 && t->scheme_.smoothing <= 0.25, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-vof_hric_smoothing must be in [0, 0.25], got %g", (double)t->scheme_.smoothing);
  t->scheme_.scheme = (FractionScheme)scheme;
  t->mix_ = mix;
  t->porous_ = porous;
  t->dim_ = layout->dim;
  t->iv_ = layout->fields[layout->find(FieldRole::Velocity)].offset;
  t->ic_ = layout->add(name, 1, FieldRole::Fraction);
  layout->bound(0.0, 1.0);
  *term = std::move(t);
  return 0;
}

} // namespace holdfast
