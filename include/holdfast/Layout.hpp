#pragma once
// The unknowns per cell: one named PetscSection field per unknown of the active models.
#include <string>
#include <vector>

namespace holdfast {

struct FieldInfo {
  std::string name; // section field name, e.g. "velocity": -fieldsplit_velocity_pc_type works
  int components;
  int offset; // first component within a cell's dof block
};

struct Layout {
  int dim = 2;
  int components = 0; // dofs per cell
  std::vector<FieldInfo> fields;

  int add(const std::string &name, int ncomp) {
    fields.push_back({name, ncomp, components});
    components += ncomp;
    return fields.back().offset;
  }
  int indexOf(const std::string &name) const {
    for (size_t f = 0; f < fields.size(); ++f)
      if (fields[f].name == name) return (int)f;
    return -1;
  }
};

} // namespace holdfast
