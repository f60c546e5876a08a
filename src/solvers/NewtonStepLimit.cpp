#include "holdfast/NewtonStepLimit.hpp"
#include <algorithm>
#include <limits>

namespace holdfast {

double NewtonStepLimit(PetscInt target, PetscInt iterations) {
  if (target <= 0 || iterations <= target) return std::numeric_limits<double>::infinity();
  return std::max(0.5, (double)target / (double)iterations);
}

} // namespace holdfast
