#pragma once
// The unknowns per cell: one named PetscSection field per unknown of the active models, each with the
// role it plays. The core (time-error tolerances, IDA's differential/algebraic split, solver defaults,
// SIMPLE's blocks, bounds, output) works from these roles and never from a field's name; the names are
// the user's handle (-fieldsplit_<name>_pc_type) and the output's column names.
#include <limits>
#include <string>
#include <vector>

namespace holdfast {

enum class FieldRole {
  Velocity,     // momentum unknown of a phase set: SIMPLE's predictor, the Schur split's first block
  Pressure,     // the constraint's multiplier: SIMPLE's correction, the Schur complement
  Fraction,     // a transported volume fraction, bounded
  Displacement, // a transported Eulerian displacement
  Material,     // another field carried with the material (an accumulated plastic strain)
  Auxiliary,    // an algebraic or elliptic field without a time derivative of its own
  Global,       // unknowns of the whole domain, not of a cell (a Lagrange multiplier, a hull's roll)
};

struct FieldInfo {
  std::string name; // section field name: -fieldsplit_<name>_pc_type works
  int components;
  int offset; // first component within a cell's dof block, or within the global block
  FieldRole role;
  std::string phaseSet; // the velocity/pressure set a field belongs to ("mixture")
  bool differential;    // has a time derivative: in the time-error test, differential for IDA
  double lower, upper;  // physical bounds of every component; Newton iterates are projected into them
  // No other field's equation reads it (an Eulerian displacement that measures the motion and does not
  // drive it): a step may solve it after the others, with them held (-holdfast_followers).
  bool follower = false;
  bool global() const { return role == FieldRole::Global; }
  bool bounded() const {
    return lower > -std::numeric_limits<double>::infinity() ||
           upper < std::numeric_limits<double>::infinity();
  }
};

struct Layout {
  int dim = 2;
  int components = 0; // dofs per cell
  int globals = 0;    // global dofs, held once (by the first rank) and seen by every cell's kernels
  // The momentum's viscosity is a yield stress over the strain rate (a granular soil, a Bingham fluid): it
  // varies by orders of magnitude between neighbours, which the solver defaults take into account.
  bool viscoplastic = false;
  std::vector<FieldInfo> fields;

  // Appends a field; returns its offset. Velocity, fraction and displacement fields are differential,
  // pressure and auxiliary fields algebraic.
  int add(const std::string &name, int ncomp, FieldRole role, const std::string &phaseSet = "mixture") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const bool differential = role != FieldRole::Pressure && role != FieldRole::Auxiliary;
    fields.push_back({name, ncomp, components, role, phaseSet, differential, -inf, inf});
    components += ncomp;
    return fields.back().offset;
  }
  // Appends a global field; returns its offset within the global block.
  int addGlobal(const std::string &name, int ncomp, bool differential) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    fields.push_back({name, ncomp, globals, FieldRole::Global, "", differential, -inf, inf});
    globals += ncomp;
    return fields.back().offset;
  }
  // Sets the bounds of the field added last.
  void bound(double lower, double upper) {
    fields.back().lower = lower;
    fields.back().upper = upper;
  }
  // Marks the field added last as a follower (FieldInfo::follower).
  void follow() { fields.back().follower = true; }
  bool anyFollower() const {
    for (const FieldInfo &f : fields)
      if (f.follower) return true;
    return false;
  }
  int indexOf(const std::string &name) const {
    for (size_t f = 0; f < fields.size(); ++f)
      if (fields[f].name == name) return (int)f;
    return -1;
  }
  // The first field with this role (in a phase set), or -1.
  int find(FieldRole role, const std::string &phaseSet = "mixture") const {
    for (size_t f = 0; f < fields.size(); ++f)
      if (fields[f].role == role && fields[f].phaseSet == phaseSet) return (int)f;
    return -1;
  }
  bool anyBounded() const {
    for (const FieldInfo &f : fields)
      if (f.bounded()) return true;
    return false;
  }
};

} // namespace holdfast
