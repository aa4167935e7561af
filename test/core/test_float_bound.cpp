#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "laser_moving_obstacles/core/float_bound.h"

using laser_moving_obstacles::floatAtLeast;

namespace {

/// floatAtLeast(bound) is at least `bound`, and the float below it is below `bound`: so it is the
/// smallest such float, and comparing a float with it is comparing it with `bound`.
void expectSmallestFloatAtLeast(double bound) {
  const float at_least = floatAtLeast(bound);
  EXPECT_GE(static_cast<double>(at_least), bound) << "bound " << bound;
  const float below = std::nextafter(at_least, -std::numeric_limits<float>::infinity());
  EXPECT_LT(static_cast<double>(below), bound) << "bound " << bound;
}

}  // namespace

TEST(FloatBound, IsTheSmallestFloatAtLeastTheBound) {
  for (double bound : {0.0064, 0.01, 0.0, 1.0, 0.1 * 0.1, 0.08 * 0.08, 1e-30, 3e38}) expectSmallestFloatAtLeast(bound);
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> exponent(-20.0, 20.0);
  for (int i = 0; i < 100000; ++i) {
    const double bound = std::exp2(exponent(random));
    expectSmallestFloatAtLeast(bound);
    // Bounds that are floats already, and a hair either side of them.
    const double as_float = static_cast<double>(static_cast<float>(bound));
    expectSmallestFloatAtLeast(as_float);
    expectSmallestFloatAtLeast(std::nextafter(as_float, 0.0));
    expectSmallestFloatAtLeast(std::nextafter(as_float, 1e300));
  }
}
