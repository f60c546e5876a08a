#include "models/granular/DisplacementKinematics.hpp"
#include "models/granular/EulerianStrain.hpp"
#include <cmath>

namespace holdfast {

PetscErrorCode DisplacementKinematics::create(MPI_Comm comm, const Mesh &mesh,
                                              std::unique_ptr<Physics> *physics) {
  PetscCheck(mesh.dim == 2, comm, PETSC_ERR_SUP, "-holdfast_physics kinematics is 2D");
  auto m = std::make_unique<DisplacementKinematics>();
  m->layout_.dim = 2;
  m->layout_.add("displacement", 2, FieldRole::Displacement);
  static const char *const motions[] = {"shear", "rotation", "expansion"};
  PetscInt motion = 0, nc = 2;
  PetscBool centreSet = PETSC_FALSE;
  PetscInt form = (PetscInt)m->transport_.form;
  PetscOptionsBegin(comm, NULL, "Prescribed motion for the displacement transport (verification)",
                    "holdfast");
  PetscCall(PetscOptionsEList("-kinematics_motion", "Prescribed velocity field: shear, rotation or expansion",
                              NULL, motions, 3, motions[motion], &motion, NULL));
  PetscCall(PetscOptionsReal("-kinematics_rate",
                             "Shear rate gamma_dot, angular velocity omega or expansion rate e [1/s]", NULL,
                             m->rate_, &m->rate_, NULL));
  PetscCall(PetscOptionsRealArray(
      "-kinematics_centre", "Rotation centre x0,y0, or a point x0,y0 on the line of zero shear velocity [m]",
      NULL, m->centre_, &nc, &centreSet));
  PetscCall(PetscOptionsEList("-granular_displacement_form",
                              "Displacement transport: conservative (3.33, thesis) or advective", NULL,
                              kDisplacementFormNames, 2, kDisplacementFormNames[form], &form, NULL));
  PetscOptionsEnd();
  PetscCheck(!centreSet || nc == 2, comm, PETSC_ERR_ARG_SIZ, "-kinematics_centre needs x0,y0, got %d numbers",
             (int)nc);
  m->motion_ = (Motion)motion;
  m->transport_.form = (DisplacementForm)form;
  *physics = std::move(m);
  return 0;
}

void DisplacementKinematics::velocity(const double *x, double *v) const {
  const double dx = x[0] - centre_[0], dy = x[1] - centre_[1];
  v[0] = v[1] = 0.0;
  switch (motion_) {
  case Shear:
    v[0] = rate_ * dy, v[1] = 0.0;
    break;
  case Rotation:
    v[0] = -rate_ * dy, v[1] = rate_ * dx;
    break;
  case Expansion:
    v[0] = rate_ * dx, v[1] = rate_ * dy;
    break;
  }
}

void DisplacementKinematics::exact(const double *x, double t, double *u) const {
  const double dx = x[0] - centre_[0], dy = x[1] - centre_[1];
  u[0] = u[1] = 0.0;
  switch (motion_) {
  case Shear:
    u[0] = rate_ * t * dy, u[1] = 0.0;
    break;
  case Rotation: { // X - x0 = R(-omega t) (x - x0)
    const double c = std::cos(rate_ * t), s = std::sin(rate_ * t);
    u[0] = dx - (c * dx + s * dy);
    u[1] = dy - (-s * dx + c * dy);
    break;
  }
  case Expansion: { // X - x0 = (x - x0) exp(-e t)
    const double f = 1.0 - std::exp(-rate_ * t);
    u[0] = f * dx, u[1] = f * dy;
    break;
  }
  }
}

void DisplacementKinematics::cellDerived(const CellGeom &, const double *, const double *Q, double,
                                         double *out) const {
  const EulerianStrain e(Q, 2);
  out[0] = e.detF;
  out[1] = e.b[0][0];
  out[2] = e.b[0][1];
  out[3] = e.b[1][1];
}

} // namespace holdfast
