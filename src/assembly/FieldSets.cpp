#include "holdfast/FieldSets.hpp"
#include <algorithm>

namespace holdfast {

FieldSets::~FieldSets() {
  for (IS &is : is_) ISDestroy(&is);
}

PetscErrorCode FieldSets::create(DM dm, const Layout &layout) {
  layout_ = &layout;
  PetscInt nf;
  char **names;
  IS *fields;
  PetscCall(DMCreateFieldIS(dm, &nf, &names, &fields));
  PetscCheck(nf == (PetscInt)layout.fields.size(), PetscObjectComm((PetscObject)dm), PETSC_ERR_PLIB,
             "The DM has %d fields, the layout %d", (int)nf, (int)layout.fields.size());
  is_.assign(fields, fields + nf);
  for (PetscInt f = 0; f < nf; ++f) PetscCall(PetscFree(names[f]));
  PetscCall(PetscFree(names));
  PetscCall(PetscFree(fields));
  return 0;
}

PetscErrorCode FieldSets::followers(IS *is) const {
  std::vector<IS> parts;
  for (size_t f = 0; f < is_.size(); ++f)
    if (layout_->fields[f].follower) parts.push_back(is_[f]);
  PetscCall(ISConcatenate(PetscObjectComm((PetscObject)is_[0]), (PetscInt)parts.size(), parts.data(), is));
  PetscCall(ISSort(*is));
  return 0;
}

PetscErrorCode FieldSets::set(Vec v, int field, PetscScalar value) const {
  PetscCall(VecISSet(v, is_[field], value));
  return 0;
}

PetscErrorCode FieldSets::scale(Vec v, int field, PetscScalar factor) const {
  Vec sub;
  PetscCall(VecGetSubVector(v, is_[field], &sub));
  PetscCall(VecScale(sub, factor));
  PetscCall(VecRestoreSubVector(v, is_[field], &sub));
  return 0;
}

PetscErrorCode FieldSets::boundStep(Vec X, Vec Y, PetscBool *changed) const {
  *changed = PETSC_FALSE;
  for (size_t f = 0; f < is_.size(); ++f) {
    const FieldInfo &info = layout_->fields[f];
    if (!info.bounded()) continue;
    Vec xf, yf;
    PetscInt n;
    const PetscScalar *x;
    PetscScalar *y;
    PetscCall(VecGetSubVector(X, is_[f], &xf));
    PetscCall(VecGetSubVector(Y, is_[f], &yf));
    PetscCall(VecGetLocalSize(xf, &n));
    PetscCall(VecGetArrayRead(xf, &x));
    PetscCall(VecGetArray(yf, &y));
    for (PetscInt i = 0; i < n; ++i) {
      const double next = x[i] - y[i], clipped = std::min(info.upper, std::max(info.lower, next));
      if (clipped != next) {
        y[i] = x[i] - clipped;
        *changed = PETSC_TRUE;
      }
    }
    PetscCall(VecRestoreArray(yf, &y));
    PetscCall(VecRestoreArrayRead(xf, &x));
    PetscCall(VecRestoreSubVector(Y, is_[f], &yf));
    PetscCall(VecRestoreSubVector(X, is_[f], &xf));
  }
  return 0;
}

PetscErrorCode FieldSets::bounds(Vec lower, Vec upper) const {
  PetscCall(VecSet(lower, PETSC_NINFINITY));
  PetscCall(VecSet(upper, PETSC_INFINITY));
  for (size_t f = 0; f < is_.size(); ++f) {
    const FieldInfo &info = layout_->fields[f];
    if (!info.bounded()) continue;
    PetscCall(set(lower, (int)f, info.lower));
    PetscCall(set(upper, (int)f, info.upper));
  }
  return 0;
}

PetscErrorCode ClipField(Vec X, IS is, double lower, double upper) {
  Vec xf;
  PetscInt n;
  PetscScalar *x;
  PetscCall(VecGetSubVector(X, is, &xf));
  PetscCall(VecGetLocalSize(xf, &n));
  PetscCall(VecGetArray(xf, &x));
  for (PetscInt i = 0; i < n; ++i) x[i] = std::min(upper, std::max(lower, x[i]));
  PetscCall(VecRestoreArray(xf, &x));
  PetscCall(VecRestoreSubVector(X, is, &xf));
  return 0;
}

} // namespace holdfast
