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
  EXPECT_NEAR(estimate.scale_error, 0.09, 1e-3);  // segments of 0.6 m: their chords, not their arcs
  EXPECT_NEAR(estimate.heading_drift, 1.5 * degree, 1e-6);
  EXPECT_NEAR(estimate.travel, WheelDrift::kMemory, 0.15 * WheelDrift::kMemory);  // forgets: about kMemory weighed
  EXPECT_EQ(describe(estimate).substr(0, 54), "wheels report 9.0 % too far, turn 1.50 deg/m too much ");
  // Noise of a few millimetres per scan on 1 cm steps (a loosely mounted scanner at 40 Hz) does
  // not read as a scale error: the segments are long.
  WheelDrift jittered;
  for (int step = 0; step < 2000; ++step) {
    const double jitter = (step % 2 == 0 ? 1.0 : -1.0) * 0.003;
    jittered.add(Pose2(0.01, 0.0, 0.0), Pose2(0.01 + jitter, jitter, 0.0));
  }
  EXPECT_NEAR(jittered.estimate().scale_error, 0.0, 0.01);
  // Recalibrated wheels: after 100 m of exact motion the old error is forgotten.
  for (int step = 0; step < 500; ++step) drift.add(Pose2(0.2, 0.0, 0.0), Pose2(0.2, 0.0, 0.0));
  estimate = drift.estimate();
  EXPECT_NEAR(estimate.scale_error, 0.0, 0.01 * 0.09);
  EXPECT_NEAR(estimate.heading_drift, 0.0, 0.01 * degree);
}
