#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "laser_moving_obstacles/core/motion_support.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_scan.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

constexpr double kScanPeriod = 0.025;   // s, 40 Hz
constexpr double kWindow = 0.5;         // s
constexpr double kMaxShadowSpeed = 0.09;  // m/s

/// A wall 3 m ahead, partly hidden by a post 1.5 m ahead at lateral offset `post_y`, seen from
/// the sensor at `sensor` (in the frame of that scene).
ScanFeatures wallBehindPost(double post_y, unsigned seed, const Pose2& sensor = Pose2()) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.005;
  scanner.seed = seed;
  const Pose2 sensor_from_scene = sensor.inverse();
  const auto seen = [&](double x, double y) { return sensor_from_scene.transform(Eigen::Vector2d(x, y)); };
  const std::vector<float> ranges =
      scanner.scan({Shape::segment(seen(3.0, -1.0), seen(3.0, 1.0)), Shape::circle(seen(1.5, post_y), 0.1)});
  ScanPerception perception;
  return perception.process(ScanView(ranges, scanner.geometry));
}

/// Support flags of the last of `scans` scans, the post at post_y(k) and the sensor at pose(k),
/// as its odometry says. `scene_moves_along`: the scene is fixed in the sensor's frame (it moves
/// with the sensor) rather than in the fixed frame.
template <typename PostY, typename SensorPose>
std::vector<std::uint8_t> lastSupport(int scans, PostY post_y, SensorPose pose, ScanFeatures* last = nullptr,
                                      bool scene_moves_along = true) {
  MotionSupport support;
  RangeNoiseModel noise;
  std::vector<std::uint8_t> flags;
  for (int k = 0; k < scans; ++k) {
    const ScanFeatures features =
        wallBehindPost(post_y(k), static_cast<unsigned>(k + 1), scene_moves_along ? Pose2() : pose(k));
    flags = support.update(features, 100.0 + k * kScanPeriod, pose(k), kWindow, kMaxShadowSpeed, noise);
    if (last) *last = features;
  }
  return flags;
}

/// Every real point supports motion; the wall's two apparent ends beside the post do or do not.
void expectSupport(const std::vector<std::uint8_t>& flags, const ScanFeatures& features, bool apparent_supported) {
  ASSERT_EQ(flags.size(), features.significant_points.size());
  std::size_t apparent = 0;
  for (std::size_t k = 0; k < flags.size(); ++k) {
    const bool is_apparent = features.significant_points[k].apparent;
    apparent += is_apparent;
    EXPECT_EQ(flags[k], !is_apparent || apparent_supported ? 1 : 0) << "point " << k;
  }
  EXPECT_EQ(apparent, 2u);
}

const auto kStill = [](int) { return Pose2(); };
const auto kPostStill = [](int) { return 0.3; };

}  // namespace

TEST(MotionSupport, ApparentEndsBehindAStillOccluderSupportMotionWhenTheSensorIsStill) {
  ScanFeatures features;
  const std::vector<std::uint8_t> flags = lastSupport(30, kPostStill, kStill, &features);
  expectSupport(flags, features, true);
}

TEST(MotionSupport, ApparentEndsDoNotSupportMotionBeforeTheSensorIsKnownStillForAWindow) {
  ScanFeatures features;
  const int scans = static_cast<int>(kWindow / kScanPeriod) - 2;  // less than one window
  const std::vector<std::uint8_t> flags = lastSupport(scans, kPostStill, kStill, &features);
  expectSupport(flags, features, false);
}

TEST(MotionSupport, AMovingOccluderCastsAShadowThatSupportsNothing) {
  // The post walks sideways at 0.5 m/s: its edges cross beams every scan.
  ScanFeatures features;
  const std::vector<std::uint8_t> flags =
      lastSupport(25, [](int k) { return 0.3 - 0.5 * kScanPeriod * k; }, kStill, &features);
  expectSupport(flags, features, false);
}

TEST(MotionSupport, ATravellingSensorMovesEveryShadowEdge) {
  // The scene is the same in the sensor frame, but the odometry says the sensor drives at
  // 0.2 m/s: the post and its shadow edges on the wall move with it.
  ScanFeatures features;
  const auto driving = [](int k) { return Pose2(0.2 * kScanPeriod * k, 0.0, 0.0); };
  expectSupport(lastSupport(30, kPostStill, driving, &features), features, false);
  // The sensor drives sideways at 0.1 m/s past the still post: the post's shadow edges on the
  // wall, twice as far away, slide at 0.1 m/s, more than kMaxShadowSpeed.
  const auto sideways = [](int k) { return Pose2(0.0, 0.1 * kScanPeriod * k, 0.0); };
  expectSupport(lastSupport(30, kPostStill, sideways, &features, false), features, false);
}

TEST(MotionSupport, ASensorTurningAboutItselfMovesNoShadowEdge) {
  // The sensor turns at 0.7 rad/s (4 beams per scan) in front of the still post and wall: the
  // shadow edges stay where they are, and the apparent ends support motion as for a still sensor.
  // (The previous scan's beam nearest to the same direction is compared: turning by a fraction
  // of a beam more, an edge between the two may fail the check, and support nothing.)
  ScanFeatures features;
  const double beams_per_scan = 4.0;
  const auto turning = [&](int k) { return Pose2(0.0, 0.0, beams_per_scan * degrees(0.25) * k); };
  expectSupport(lastSupport(30, kPostStill, turning, &features, false), features, true);
  // Turning with the post walking sideways at 0.5 m/s, they slide with the post.
  expectSupport(lastSupport(30, [](int k) { return 0.3 - 0.5 * kScanPeriod * k; }, turning, &features, false),
                features, false);
}

TEST(MotionSupport, PreviousFlagsAreThoseOfThePreviousScanAndResetForgetsThem) {
  MotionSupport support;
  RangeNoiseModel noise;
  std::vector<std::uint8_t> before;
  for (int k = 0; k < 30; ++k) {
    const ScanFeatures features = wallBehindPost(0.3, static_cast<unsigned>(k + 1));
    if (k > 0) before = support.current();
    support.update(features, 100.0 + k * kScanPeriod, Pose2(), kWindow, kMaxShadowSpeed, noise);
  }
  EXPECT_EQ(support.previous(), before);
  support.reset();
  const ScanFeatures features = wallBehindPost(0.3, 99);
  expectSupport(support.update(features, 101.0, Pose2(), kWindow, kMaxShadowSpeed, noise), features, false);
}

TEST(MotionSupport, AnObjectCutByAnEdgeOfTheScanSupportsNothing) {
  // A wall behind the scanner's right, running through beam 0's direction (-135 deg), and a post
  // ahead. The wall is seen in part, and a turning sensor shows more or less of it: even its real
  // end supports no motion. The post's points do.
  SyntheticScanner scanner;
  const std::vector<float> ranges =
      scanner.scan({Shape::segment({-4.0, -2.0}, {0.0, -2.0}), Shape::circle({2.0, 0.0}, 0.1)});
  ScanPerception perception;
  const ScanFeatures features = perception.process(ScanView(ranges, scanner.geometry));
  MotionSupport support;
  const std::vector<std::uint8_t>& flags =
      support.update(features, 100.0, Pose2(), kWindow, kMaxShadowSpeed, RangeNoiseModel());
  ASSERT_EQ(flags.size(), features.significant_points.size());
  std::size_t wall_points = 0, post_real_points = 0;
  for (std::size_t k = 0; k < flags.size(); ++k) {
    const SignificantPoint& point = features.significant_points[k];
    const ScanObject& object = features.objects[point.object];
    const bool cut = features.segment_beams[object.beams.begin] == 0;
    if (cut) {
      ++wall_points;
      EXPECT_EQ(flags[k], 0) << "point " << k << " on beam " << point.beam;
    } else if (!point.apparent) {
      ++post_real_points;
      EXPECT_EQ(flags[k], 1) << "point " << k << " on beam " << point.beam;
    }
  }
  EXPECT_GE(wall_points, 2u);
  EXPECT_GE(post_real_points, 2u);
}
