#pragma once
// Verification of the displacement chain alone (ch. 5 digest section 5.2): the displacement transported
// by a prescribed motion with an exact solution, c_S = 1, and boundary values from that solution:
//   shear:     v = (gamma_dot (y - y0), 0),  u = (gamma_dot t (y - y0), 0),  b = [[1 + g^2, g], [g, 1]];
//   rotation:  v = omega (-(y - y0), x - x0), u = x - X with X the point rotated back by omega t;
//   expansion: v = e (x - x0, y - y0) with div v = 2 e, u = (x - x0)(1 - exp(-e t)): only the advective
//              form of the transport is exact for it.
// Both displacements are linear in x, so the least-squares gradients are exact and what remains is the
// time discretisation. Unknowns: the displacement (2D).
#include "holdfast/Mesh.hpp"
#include "holdfast/Physics.hpp"
#include "models/granular/MaterialTransport.hpp"
#include <memory>
#include <petscsys.h>

namespace holdfast {

class DisplacementKinematics : public PhysicsT<DisplacementKinematics> {
public:
  // Reads -kinematics_* and -granular_displacement_form.
  static PetscErrorCode create(MPI_Comm comm, const Mesh &mesh, std::unique_ptr<Physics> *physics);

  const Layout &layout() const override { return layout_; }
  int numGradients() const override { return 2; }
  // Gradients from interior neighbours only (exact for a linear field): the boundary's exact values
  // against the cells' time-discretisation error would make an O(dt/h) gradient error there.
  bool boundaryInGradient(int, int) const override { return false; }
  void initialState(const CellGeom &, double *U) const override { U[0] = U[1] = 0.0; }
  bool exactSolution(const double *x, double t, double *U) const override {
    exact(x, t, U);
    return true;
  }
  std::vector<std::string> derivedFields() const override { return {"det_F", "b_xx", "b_xy", "b_yy"}; }
  void cellDerived(const CellGeom &, const double *U, const double *Q, double time,
                   double *out) const override;

  template <class S>
  void faceDifferencesT(const FaceGeom &, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                        const S *, const StepContext &, S *delta) const {
    for (int k = 0; k < 2; ++k) delta[k] = UR[k] - UL[k];
  }
  template <class S>
  void boundaryDifferencesT(const FaceGeom &f, const CellGeom &, const S *UP, const S *,
                            const StepContext &ctx, S *delta) const {
    double ub[2];
    exact(f.x, ctx.time, ub);
    for (int k = 0; k < 2; ++k) delta[k] = ub[k] - UP[k];
  }
  template <class S>
  void interiorFluxT(const FaceGeom &f, const CellGeom &, const CellGeom &, const S *UL, const S *UR,
                     const S *QL, const S *QR, const S *, const StepContext &, S *F) const {
    const double FS = normalFlux(f);
    transport_.faceFlux(S(FS), UL, UR, QL, QR, f, S(FS > 0 ? 1.0 : 0.0), 2, 2, F);
  }
  template <class S>
  void boundaryFluxT(const FaceGeom &f, const CellGeom &, const S *UP, const S *, const S *,
                     const StepContext &ctx, S *F) const {
    const double FS = normalFlux(f);
    double ub[2];
    exact(f.x, ctx.time, ub);
    const S UB[2] = {S(ub[0]), S(ub[1])};
    transport_.boundaryFlux(S(FS), UP, UB, 2, F);
  }
  template <class S>
  void cellResidualT(const CellGeom &c, const S *U, const S *Udot, const S *, const S *, const S *,
                     const StepContext &, S *R) const {
    double v[2];
    velocity(c.x, v);
    const S vS[2] = {S(v[0]), S(v[1])};
    transport_.cellResidual(c.volume, U, Udot, vS, S(motion_ == Expansion ? 2 * rate_ : 0.0), 2, R);
  }

private:
  void velocity(const double *x, double *v) const;
  void exact(const double *x, double t, double *u) const;
  double normalFlux(const FaceGeom &f) const {
    double v[2];
    velocity(f.x, v);
    return (v[0] * f.n[0] + v[1] * f.n[1]) * f.area;
  }

  Layout layout_;
  MaterialTransport transport_;
  enum Motion { Shear, Rotation, Expansion } motion_ = Shear;
  double rate_ = 1;               // gamma_dot, omega or e [1/s]
  double centre_[2] = {0.5, 0.5}; // x0, y0 [m]
};

} // namespace holdfast
