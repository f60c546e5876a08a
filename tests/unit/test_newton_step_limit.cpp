// The step limit of -holdfast_newton_target: none at or under the target, target / iterations above it, and
// never below half the last step.
#include "holdfast/NewtonStepLimit.hpp"
#include <gtest/gtest.h>
#include <cmath>

using namespace holdfast;

TEST(NewtonStepLimit, CutsByTargetOverIterationsAboveTheTarget) {
  EXPECT_TRUE(std::isinf(NewtonStepLimit(0, 40)));
  EXPECT_TRUE(std::isinf(NewtonStepLimit(5, 3)));
  EXPECT_TRUE(std::isinf(NewtonStepLimit(5, 5)));
  EXPECT_DOUBLE_EQ(NewtonStepLimit(5, 6), 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(NewtonStepLimit(5, 8), 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(NewtonStepLimit(5, 10), 0.5);
  EXPECT_DOUBLE_EQ(NewtonStepLimit(5, 60), 0.5);
}
