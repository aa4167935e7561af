#include <gtest/gtest.h>

#include <cmath>

#include "laser_moving_obstacles/core/wheel_drift.h"

using namespace laser_moving_obstacles;

TEST(WheelDrift, MeasuresScaleAndHeadingDriftAndForgets) {
  WheelDrift drift;
  EXPECT_FALSE(drift.estimate().known);
  // 50 m on wheels reporting 9 % too far and turning 1.5 deg/m too much to the left.
  const double degree = M_PI / 180.0;
  for (int step = 0; step < 250; ++step) drift.add(Pose2(0.218, 0.0, 0.3 * degree), Pose2(0.2, 0.0, 0.0));
  WheelDriftEstimate estimate = drift.estimate();
  ASSERT_TRUE(estimate.known);
  EXPECT_NEAR(estimate.scale_error, 0.09, 1e-9);
  EXPECT_NEAR(estimate.heading_drift, 1.5 * degree, 1e-9);
  EXPECT_NEAR(estimate.travel, WheelDrift::kMemory, 0.1 * WheelDrift::kMemory);  // forgets: about kMemory weighed
  EXPECT_EQ(describe(estimate), "wheels report 9.0 % too far, turn 1.50 deg/m too much left (last 18 m)");
  // Recalibrated wheels: after 100 m of exact motion the old error is forgotten.
  for (int step = 0; step < 500; ++step) drift.add(Pose2(0.2, 0.0, 0.0), Pose2(0.2, 0.0, 0.0));
  estimate = drift.estimate();
  EXPECT_NEAR(estimate.scale_error, 0.0, 0.01 * 0.09);
  EXPECT_NEAR(estimate.heading_drift, 0.0, 0.01 * degree);
}
