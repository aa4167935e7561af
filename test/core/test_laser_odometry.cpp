#include <gtest/gtest.h>

#include <cmath>

#include "laser_moving_obstacles/core/laser_odometry.h"
#include "synthetic_room.h"

namespace laser_moving_obstacles {
namespace {

using namespace testing_support;

constexpr double kDegree = M_PI / 180.0;

void expectPoseNear(const Pose2& actual, const Pose2& expected, double xy, double yaw) {
  EXPECT_NEAR(actual.x, expected.x, xy);
  EXPECT_NEAR(actual.y, expected.y, xy);
  EXPECT_NEAR(wrapAngle(actual.yaw - expected.yaw), 0.0, yaw);
}

TEST(LaserOdometry, RecoversKnownMotionsInARoom) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  const auto room = furnishedRoom();
  const Pose2 start(0.3, -0.2, 0.1);
  // No prior: the first guess is no motion. One second apart, like 1 Hz keyframes.
  for (const Pose2& motion : {Pose2(0.2, 0.05, 0.1), Pose2(-0.1, 0.15, -0.1), Pose2(0.0, 0.0, 0.15)}) {
    LaserOdometry odometry;
    scanner.seed = 1;
    EXPECT_EQ(odometry.update(scanPointsFrom(scanner, room, start), 0.0).status, OdometryStatus::First);
    scanner.seed = 2;
    const auto& estimate = odometry.update(scanPointsFrom(scanner, room, start * motion), 1.0);
    EXPECT_EQ(estimate.status, OdometryStatus::Ok);
    expectPoseNear(estimate.motion, motion, 0.01, 0.3 * kDegree);
    expectPoseNear(estimate.pose, motion, 0.01, 0.3 * kDegree);  // the first scan is the origin
    EXPECT_GT(estimate.goodness, 0.8);
  }
}

TEST(LaserOdometry, LargeStepWithAWheelPrior) {
  // 0.5 m and 20 degrees between scans, as on the 1 Hz figure-eight recording.
  SyntheticScanner scanner;
  const auto room = furnishedRoom();
  const Pose2 motion(0.5, 0.1, 20.0 * kDegree);
  const Pose2 wheel(0.47, 0.12, 19.0 * kDegree);  // a few cm and a degree off
  LaserOdometry odometry;
  odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.0);
  const auto& estimate = odometry.update(scanPointsFrom(scanner, room, motion), 1.0, wheel);
  EXPECT_EQ(estimate.status, OdometryStatus::Ok);
  expectPoseNear(estimate.pose, motion, 0.01, 0.3 * kDegree);
}

TEST(LaserOdometry, KeyScanTracksAFortyHertzPathWithoutDrift) {
  // 1 m/s and 20 deg/s at 40 Hz for 2 s: steps of 2.5 cm, below the spacing of the wall points.
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  Pose2 truth(-1.0, -0.5, 0.0);
  const Pose2 start = truth;
  const Pose2 step(0.025, 0.0, 0.5 * kDegree);
  int fallbacks = 0;
  for (int scan = 0; scan <= 80; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    const auto& estimate = odometry.update(scanPointsFrom(scanner, room, truth), scan / 40.0);
    fallbacks += isFallback(estimate.status);
    if (scan < 80) truth = truth * step;
  }
  const Pose2 travelled = start.inverse() * truth;  // 2 m
  EXPECT_EQ(fallbacks, 0);
  expectPoseNear(odometry.estimate().pose, travelled, 0.02, 0.5 * kDegree);  // < 1 % of distance
  EXPECT_GT(odometry.estimate().velocity.x(), 0.9);
  EXPECT_LT(odometry.estimate().velocity.x(), 1.1);
}

TEST(LaserOdometry, CorridorFallsBackToThePriorAlongItsAxis) {
  SyntheticScanner scanner;
  const auto corridor = longCorridor();
  LaserOdometry odometry;
  const auto& first = odometry.update(scanPointsFrom(scanner, corridor, Pose2()), 0.0);
  EXPECT_LT(first.constraint_ratio, odometry.params().min_constraint_ratio);
  // The robot drives 0.3 m along the corridor and drifts 5 cm sideways; the wheels say 0.28 m
  // straight ahead. Along the axis only the wheels know; across it ICP does.
  const Pose2 motion(0.3, 0.05, 0.0);
  const auto& estimate =
      odometry.update(scanPointsFrom(scanner, corridor, motion), 0.5, Pose2(0.28, 0.0, 0.0));
  EXPECT_EQ(estimate.status, OdometryStatus::Degenerate);
  EXPECT_NEAR(estimate.pose.x, 0.28, 1e-3);
  EXPECT_NEAR(estimate.pose.y, 0.05, 0.01);
  EXPECT_NEAR(estimate.pose.yaw, 0.0, 0.3 * kDegree);
  EXPECT_GT(estimate.motion_covariance(0, 0), 10.0 * estimate.motion_covariance(1, 1));
}

TEST(LaserOdometry, EmptyScanFallsBackAndRecovers) {
  SyntheticScanner scanner;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.0);
  const std::vector<Point2> empty;
  const auto& blind = odometry.update(empty, 0.1, Pose2(0.1, 0.0, 0.0));
  EXPECT_EQ(blind.status, OdometryStatus::TooFewPoints);
  expectPoseNear(blind.pose, Pose2(0.1, 0.0, 0.0), 1e-9, 1e-9);
  EXPECT_GT(blind.covariance(0, 0), 0.0);
  const auto& back = odometry.update(scanPointsFrom(scanner, room, Pose2(0.2, 0.0, 0.0)), 0.2,
                                     Pose2(0.1, 0.0, 0.0));
  EXPECT_EQ(back.status, OdometryStatus::Ok);
  expectPoseNear(back.pose, Pose2(0.2, 0.0, 0.0), 0.01, 0.3 * kDegree);

  LaserOdometry starts_blind;
  EXPECT_EQ(starts_blind.update(empty, 0.0).status, OdometryStatus::First);
  EXPECT_EQ(starts_blind.update(scanPointsFrom(scanner, room, Pose2()), 0.1).status,
            OdometryStatus::TooFewPoints);  // no key scan yet: this one becomes it
  EXPECT_EQ(starts_blind.update(scanPointsFrom(scanner, room, Pose2()), 0.2).status, OdometryStatus::Ok);
}

TEST(LaserOdometry, NeverJumpsWhenTheSceneChangesCompletely) {
  // The sensor stands still but the scan suddenly shows another place (a kidnapped or swapped
  // sensor): the pose follows the prior instead of jumping to ICP's best guess.
  SyntheticScanner scanner;
  LaserOdometry odometry;
  odometry.update(scanPointsFrom(scanner, furnishedRoom(), Pose2()), 0.0);
  const auto& estimate = odometry.update(scanPointsFrom(scanner, longCorridor(), Pose2()), 0.1,
                                         Pose2(0.02, 0.0, 0.0));
  EXPECT_TRUE(isFallback(estimate.status)) << describe(estimate.status);
  expectPoseNear(estimate.pose, Pose2(0.02, 0.0, 0.0), 1e-9, 1e-9);
  EXPECT_TRUE(estimate.key_scan_renewed);
}

TEST(LaserOdometry, WheelsSpinningOnTheSpotAreOverruled) {
  SyntheticScanner scanner;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.0);
  ASSERT_EQ(odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.1, Pose2()).status, OdometryStatus::Ok);
  // The wheels report 0.5 m, the scans show no motion, and ICP from the constant-velocity guess
  // (standing) lands where ICP from the wheels' guess did.
  const auto& slipping = odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.2, Pose2(0.5, 0.0, 0.0));
  EXPECT_EQ(slipping.status, OdometryStatus::Ok) << describe(slipping.status);
  EXPECT_TRUE(slipping.prior_overruled);
  expectPoseNear(slipping.pose, Pose2(), 0.01, 0.3 * kDegree);
  // Agreeing wheels are not overruled.
  EXPECT_FALSE(odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.3, Pose2()).prior_overruled);
}

TEST(LaserOdometry, IcpAgainstBothPriorsFallsBackAndInflatesTheCovariance) {
  // Driving 5 cm per scan, wheels and scans agreeing; then the scans show 0.45 m more (the view
  // filled by something that moves, say), while the wheels and the constant velocity say 5 cm.
  SyntheticScanner scanner;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  double icp_variance = 0.0;
  for (int scan = 0; scan < 4; ++scan) {
    const auto& estimate = odometry.update(scanPointsFrom(scanner, room, Pose2(0.05 * scan, 0.0, 0.0)), 0.1 * scan,
                                           Pose2(0.05, 0.0, 0.0));
    ASSERT_FALSE(isFallback(estimate.status)) << describe(estimate.status);
    icp_variance = estimate.motion_covariance(0, 0);
  }
  const auto& jumped = odometry.update(scanPointsFrom(scanner, room, Pose2(0.65, 0.0, 0.0)), 0.4, Pose2(0.05, 0.0, 0.0));
  EXPECT_EQ(jumped.status, OdometryStatus::PriorDisagreement) << describe(jumped.status);
  EXPECT_FALSE(jumped.prior_overruled);
  expectPoseNear(jumped.motion, Pose2(0.05, 0.0, 0.0), 1e-9, 1e-9);
  EXPECT_GT(jumped.motion_covariance(0, 0), 10.0 * icp_variance);
}

TEST(LaserOdometry, ASlippingWheelDoesNotDragTheLaserOdometry) {
  // 5 Hz, 1 m/s with a slight turn, on wheels that report 9 % too far and turn 1.5 deg/m too much,
  // with two slip episodes in which they report 0.3 m more per scan than was driven.
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  const Pose2 step(0.2, 0.0, 2.0 * kDegree);
  Pose2 truth(-1.8, -0.6, 0.0);
  const Pose2 start = truth;
  int overruled = 0, fallbacks = 0;
  for (int scan = 0; scan <= 15; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    const double slip = (scan == 6 || scan == 11) ? 0.3 : 0.0;
    const Pose2 wheel(1.09 * step.x + slip, 0.0, step.yaw + 1.5 * kDegree * step.x);
    const auto& estimate = odometry.update(scanPointsFrom(scanner, room, truth), 0.2 * scan, wheel);
    overruled += estimate.prior_overruled;
    fallbacks += isFallback(estimate.status);
    truth = truth * step;
  }
  EXPECT_EQ(fallbacks, 0);
  EXPECT_EQ(overruled, 2);
  const Pose2 travelled = start.inverse() * (truth * step.inverse());
  expectPoseNear(odometry.estimate().pose, travelled, 0.05, 1.0 * kDegree);
  const WheelDriftEstimate& drift = odometry.estimate().wheel_drift;
  ASSERT_TRUE(drift.known);
  EXPECT_GT(drift.scale_error, 0.09);  // the slip counts too
  EXPECT_NEAR(drift.heading_drift, 1.5 * kDegree, 0.5 * kDegree);
}

TEST(LaserOdometry, ConvergesAtOneHertzWithoutWheels) {
  // 0.5 m and 20 deg between scans, no prior but the constant velocity, in the furnished room.
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  const auto room = furnishedRoom();
  const Pose2 step(0.5, 0.0, 20.0 * kDegree);
  LaserOdometry odometry;
  Pose2 truth(-1.0, -0.5, 0.0);
  const Pose2 start = truth;
  int fallbacks = 0;
  for (int scan = 0; scan <= 4; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    fallbacks += isFallback(odometry.update(scanPointsFrom(scanner, room, truth), 1.0 * scan).status);
    truth = truth * step;
  }
  EXPECT_EQ(fallbacks, 0);
  expectPoseNear(odometry.estimate().pose, start.inverse() * (truth * step.inverse()), 0.03, 0.5 * kDegree);
}

TEST(LaserOdometry, AMatchThatJumpsFromAStandstillFallsBackOnceThenIsBelieved) {
  // 10 Hz without wheels, standing still; then one scan 0.24 m further on (what a match that
  // slides along a corridor reports): 2.4 m/s gained in 0.1 s is no robot's acceleration.
  SyntheticScanner scanner;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  for (int scan = 0; scan < 5; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    EXPECT_FALSE(isFallback(odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.1 * scan).status));
  }
  const auto& jumped = odometry.update(scanPointsFrom(scanner, room, Pose2(0.24, 0.0, 0.0)), 0.5);
  EXPECT_EQ(jumped.status, OdometryStatus::TooAbrupt) << describe(jumped.status);
  expectPoseNear(jumped.pose, Pose2(), 0.01, 0.3 * kDegree);
  EXPECT_TRUE(jumped.key_scan_renewed);
  // A second abrupt step in a row is believed: the sensor did move.
  const auto& believed = odometry.update(scanPointsFrom(scanner, room, Pose2(0.48, 0.0, 0.0)), 0.6);
  EXPECT_EQ(believed.status, OdometryStatus::Ok) << describe(believed.status);
  expectPoseNear(believed.pose, Pose2(0.24, 0.0, 0.0), 0.01, 0.3 * kDegree);
}

TEST(LaserOdometry, FollowsAStartInMotionAndAStrongAcceleration) {
  // 40 Hz without wheels: already at 1 m/s at the first scan (a recording started while
  // driving), then 3 m/s^2 for half a second.
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  const double rate = 40.0;
  const double acceleration = 3.0;
  double speed = 1.0, x = -1.5;
  int fallbacks = 0;
  for (int scan = 0; scan <= 40; ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    fallbacks += isFallback(odometry.update(scanPointsFrom(scanner, room, Pose2(x, -0.5, 0.0)), scan / rate).status);
    if (scan >= 20) speed += acceleration / rate;
    x += speed / rate;
  }
  EXPECT_EQ(fallbacks, 0);
  EXPECT_NEAR(odometry.estimate().pose.x, x - speed / rate + 1.5, 0.03);
  EXPECT_NEAR(odometry.estimate().velocity.x(), speed - acceleration / rate, 0.2);
}

TEST(LaserOdometry, ResetStartsAgainAtTheOrigin) {
  SyntheticScanner scanner;
  const auto room = furnishedRoom();
  LaserOdometry odometry;
  odometry.update(scanPointsFrom(scanner, room, Pose2()), 0.0);
  odometry.update(scanPointsFrom(scanner, room, Pose2(0.1, 0.0, 0.0)), 0.1);
  odometry.reset();
  const auto& restarted = odometry.update(scanPointsFrom(scanner, room, Pose2(0.1, 0.0, 0.0)), 0.0);
  EXPECT_EQ(restarted.status, OdometryStatus::First);
  expectPoseNear(restarted.pose, Pose2(), 0.0, 0.0);
  EXPECT_EQ(restarted.velocity.norm(), 0.0);
}

}  // namespace
}  // namespace laser_moving_obstacles
