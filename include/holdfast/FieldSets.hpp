#pragma once
// The global index set of each field of the layout, for operations on one field of a vector: tolerances
// and IDA's differential flags per field, and the projection of iterates into a field's bounds. Works on
// the section's fields, so it knows nothing of how many unknowns a cell holds or where.
#include "holdfast/Layout.hpp"
#include <petscdm.h>
#include <vector>

namespace holdfast {

// Clips the entries of X in the index set is into [lower, upper].
PetscErrorCode ClipField(Vec X, IS is, double lower, double upper);

class FieldSets {
public:
  FieldSets() = default;
  FieldSets(const FieldSets &) = delete;
  FieldSets &operator=(const FieldSets &) = delete;
  ~FieldSets();
  PetscErrorCode create(DM dm, const Layout &layout);
  // Every entry of the field in v.
  PetscErrorCode set(Vec v, int field, PetscScalar value) const;
  // Every entry of the field in v times factor.
  PetscErrorCode scale(Vec v, int field, PetscScalar factor) const;
  // Changes Y so that X - Y (hence X - lambda Y for every lambda in (0, 1]) lies in every bounded field's
  // bounds; changed tells whether any entry moved.
  PetscErrorCode boundStep(Vec X, Vec Y, PetscBool *changed) const;
  // The bounds of every entry, +-infinity where a field has none (the variational inequality's).
  PetscErrorCode bounds(Vec lower, Vec upper) const;
  // The entries of every follower field (FieldInfo::follower), sorted; the caller destroys it.
  PetscErrorCode followers(IS *is) const;

private:
  const Layout *layout_ = nullptr;
  std::vector<IS> is_;
};

} // namespace holdfast
