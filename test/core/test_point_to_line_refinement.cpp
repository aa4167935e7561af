#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "laser_moving_obstacles/core/laser_odometry.h"
#include "laser_moving_obstacles/core/point_to_line_refinement.h"
#include "synthetic_room.h"

namespace laser_moving_obstacles {
namespace {

using namespace testing_support;

constexpr double kDegree = M_PI / 180.0;

/// A sparse scanner: 181 beams over 180 deg, as a SICK at 1 deg.
SyntheticScanner sparseScanner() {
  SyntheticScanner scanner;
  scanner.beams = 181;
  scanner.geometry.angle_min = static_cast<float>(-90.0 * kDegree);
  scanner.geometry.angle_increment = static_cast<float>(1.0 * kDegree);
  return scanner;
}

struct ReferenceScan {
  std::vector<Point2> points;  // usable points only, in scan order
  std::vector<SurfacePoint> surface;
};

ReferenceScan reference(const std::vector<Point2>& scan) {
  std::vector<std::uint8_t> used(scan.size());
  ReferenceScan result;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    used[i] = scan[i].allFinite();
    if (used[i]) result.points.push_back(scan[i]);
  }
  surfacePoints(scan.data(), scan.size(), used, 0.1, 0.2, result.surface);
  return result;
}

/// Brute-force nearest reference point.
auto nearestIn(const ReferenceScan& scan) {
  return [&scan](float x, float y, float& squared_distance) {
    std::size_t best = scan.points.size();
    squared_distance = std::numeric_limits<float>::infinity();
    for (std::size_t k = 0; k < scan.points.size(); ++k) {
      const float d = (scan.points[k] - Point2(x, y)).squaredNorm();
      if (d < squared_distance) {
        squared_distance = d;
        best = k;
      }
    }
    return best;
  };
}

std::vector<Point2> usable(const std::vector<Point2>& scan) {
  std::vector<Point2> points;
  for (const Point2& p : scan)
    if (p.allFinite()) points.push_back(p);
  return points;
}

// Started 4 cm and 1 deg off, on scans whose points fall on other places of the walls (the
// sensor moved by less than the beam spacing), it ends within a millimetre of the truth.
TEST(PointToLineRefinement, MovesPointsOntoTheSurfacesNotOntoPoints) {
  SyntheticScanner scanner = sparseScanner();
  const auto room = furnishedRoom();
  const Pose2 motion(0.013, -0.007, 0.3 * kDegree);
  const ReferenceScan key = reference(scanPointsFrom(scanner, room, Pose2()));
  const std::vector<Point2> current = usable(scanPointsFrom(scanner, room, motion));
  const Pose2 start = motion * Pose2(0.03, -0.025, 1.0 * kDegree);
  const PointToLineRefinement::Result result =
      PointToLineRefinement().refine(start, current.data(), current.size(), 1, key.surface, {}, nearestIn(key));
  ASSERT_TRUE(result.refined);
  EXPECT_NEAR(result.pose.x, motion.x, 0.001);
  EXPECT_NEAR(result.pose.y, motion.y, 0.001);
  EXPECT_NEAR(result.pose.yaw, motion.yaw, 0.05 * kDegree);
  EXPECT_LT(result.rms, 0.002);
  EXPECT_GT(result.matches, current.size() / 2);
}

// Between two parallel walls nothing fixes the position along them: the refinement corrects
// across the corridor and leaves the axis where it started.
TEST(PointToLineRefinement, LeavesACorridorsAxisAlone) {
  SyntheticScanner scanner = sparseScanner();
  const ReferenceScan key = reference(scanPointsFrom(scanner, longCorridor(), Pose2()));
  const std::vector<Point2> current = usable(scanPointsFrom(scanner, longCorridor(), Pose2(0.2, 0.0, 0.0)));
  const PointToLineRefinement::Result result = PointToLineRefinement().refine(
      Pose2(0.05, 0.04, 0.5 * kDegree), current.data(), current.size(), 1, key.surface, {}, nearestIn(key));
  ASSERT_TRUE(result.refined);
  EXPECT_NEAR(result.pose.x, 0.05, 1e-4);
  EXPECT_NEAR(result.pose.y, 0.0, 0.001);
  EXPECT_NEAR(result.pose.yaw, 0.0, 0.05 * kDegree);
}

TEST(PointToLineRefinement, TooFewMatchesLeaveTheStart) {
  SyntheticScanner scanner = sparseScanner();
  const ReferenceScan key = reference(scanPointsFrom(scanner, furnishedRoom(), Pose2()));
  const std::vector<Point2> far_away = {Point2(50.f, 50.f), Point2(51.f, 50.f)};
  const Pose2 start(0.1, 0.2, 0.3);
  const PointToLineRefinement::Result result =
      PointToLineRefinement().refine(start, far_away.data(), far_away.size(), 1, key.surface, {}, nearestIn(key));
  EXPECT_FALSE(result.refined);
  EXPECT_EQ(result.pose.x, start.x);
}

// The stage in the laser odometry: a sparse scanner at 5 Hz driving 0.2 m per scan with a slight
// turn, with wheels 9 % off; with the refinement the error after 3 m is a fraction of MRPT's alone.
TEST(PointToLineRefinement, MakesTheLaserOdometryOfASparseScannerMoreAccurate) {
  SyntheticScanner scanner = sparseScanner();
  scanner.noise_sigma = 0.005;
  const auto room = furnishedRoom();
  const Pose2 step(0.2, 0.0, 1.5 * kDegree);
  const auto finalError = [&](int iterations) {
    LaserOdometryParams params;
    params.point_to_line_iterations = iterations;
    LaserOdometry odometry(params);
    Pose2 truth(-1.5, -0.8, 0.0);
    const Pose2 start = truth;
    for (int scan = 0; scan <= 15; ++scan) {
      scanner.seed = static_cast<unsigned>(scan + 1);
      odometry.update(scanPointsFrom(scanner, room, truth), 0.2 * scan, Pose2(1.09 * step.x, 0.0, step.yaw));
      truth = truth * step;
    }
    const Pose2 error = (start.inverse() * (truth * step.inverse())).inverse() * odometry.estimate().pose;
    return error.distance() + 0.5 * std::fabs(error.yaw);  // m, and 0.5 m per rad
  };
  const double point_to_point = finalError(0), refined = finalError(10);
  EXPECT_LT(refined, 0.5 * point_to_point) << "point-to-point " << point_to_point << ", refined " << refined;
  EXPECT_LT(refined, 0.02);
}

}  // namespace
}  // namespace laser_moving_obstacles
