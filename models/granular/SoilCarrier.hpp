#pragma once
// The velocity that carries the soil's material fields (its Eulerian displacement, its accumulated
// plastic strain): the soil velocity c_S v (3.34) or, when the scene has the field solid_velocity, the
// elliptic solid velocity v^S (5.3), whose faces are weighted by the flow's smoothed upwind switch.
#include "holdfast/Layout.hpp"
#include "models/flow/FlowTerm.hpp"
#include "models/flow/UpwindWeight.hpp"

namespace holdfast {

struct SoilCarrier {
  SoilCarrier() = default;
  // Finds the velocity, the heavy phase's fraction and the solid velocity (if the layout has it yet).
  SoilCarrier(const Layout &layout, const UpwindWeight *upwind)
      : dim(layout.dim), iv(layout.fields[layout.find(FieldRole::Velocity)].offset),
        ic(layout.fields[layout.find(FieldRole::Fraction)].offset), upwind_(upwind) {
    const int solid = layout.indexOf("solid_velocity");
    is = solid >= 0 ? layout.fields[solid].offset : -1;
  }

  // The volume flux through a face [m^3/s], and on interior faces the left cell's donor weight *wL.
  template <class S> S faceFlux(const FlowFace<S> &face, S *wL) const {
    const FaceGeom &f = face.f;
    if (is < 0) {
      *wL = face.wL;
      return face.cf * face.Fv;
    }
    S FS = 0.0;
    for (int k = 0; k < dim; ++k) {
      const S v =
          face.boundary ? face.UR[is + k] : (1.0 - f.lambda) * face.UL[is + k] + f.lambda * face.UR[is + k];
      FS += v * f.n[k] * f.area;
    }
    *wL = face.boundary ? S(1.0) : upwind_->left(FS, f.area);
    return FS;
  }
  // A cell's carrier velocity vS and its divergence (c_S div v + v.grad c_S for the soil's).
  template <class S> void cellVelocity(const FlowCell<S> &cell, S *vS, S *divVS) const {
    const S *U = cell.U, *Q = cell.Q;
    *divVS = 0.0;
    for (int i = 0; i < dim; ++i) {
      vS[i] = is >= 0 ? U[is + i] : S(cell.heavy * U[iv + i]);
      *divVS += is >= 0 ? Q[(is + i) * dim + i]
                        : S(cell.heavy * Q[(iv + i) * dim + i] + U[iv + i] * Q[ic * dim + i]);
    }
  }

  int dim = 2, iv = 0, ic = 0, is = -1; // offsets of the velocity, the heavy fraction, the solid velocity

private:
  const UpwindWeight *upwind_ = nullptr;
};

} // namespace holdfast
