#pragma once
// The step a Newton solve's iteration count allows (-holdfast_newton_target): Newton converging in more
// iterations than the target is near the step at which it fails, and a failed step costs its iterations and
// is retried at a quarter. So the next step shrinks by target / iterations, at most to half; at or under the
// target it is left to the Courant or fixed-step rule.
#include <petscsys.h>

namespace holdfast {

// Largest ratio of the next step to the last one; +inf where the iterations set no limit (target 0: off).
double NewtonStepLimit(PetscInt target, PetscInt iterations);

} // namespace holdfast
