#include <gtest/gtest.h>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "laser_moving_obstacles/core/line_distance.h"
#include "synthetic_scan.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

/// Longest run of an object's beams that its polyline drops.
std::size_t longestDroppedRun(const ScanFeatures& features, const ScanObject& object) {
  std::size_t longest = 0, run = 0, vertex = object.polyline.begin;
  for (std::uint32_t i = object.beams.begin; i < object.beams.end; ++i) {
    if (vertex < object.polyline.end && features.polyline_beams[vertex] == features.segment_beams[i]) {
      ++vertex;
      run = 0;
    } else {
      longest = std::max(longest, ++run);
    }
  }
  EXPECT_EQ(vertex, object.polyline.end) << "polyline vertices must be object beams, in order";
  return longest;
}

struct CircleScene {
  SyntheticScanner noisy;
  std::vector<float> ranges;
  explicit CircleScene(unsigned seed) {
    noisy.noise_sigma = 0.010;
    noisy.seed = seed;
    const std::vector<Shape> shapes = {Shape::circle({2.0, 0.0}, 0.5)};
    ranges = noisy.scan(shapes);
  }
};

}  // namespace

// Table 2, object 9: a circle keeps fewer than a third of its beams. Its simplified RMSE (eq. 17)
// is asserted by test/python/experiments/test_simulated_run.py through process_bag.
TEST(Simplification, NoisyCircleIsCompressedToAThird) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    CircleScene scene(seed);
    ScanPerception perception;
    const ScanFeatures& features = perception.process(ScanView(scene.ranges, scene.noisy.geometry));
    ASSERT_EQ(features.objects.size(), 1u) << "seed " << seed;
    const ScanObject& circle = features.objects[0];
    EXPECT_GT(circle.beams.size(), 100u);
    EXPECT_LT(3 * circle.polyline.size(), circle.beams.size()) << "seed " << seed;
  }
}

TEST(Simplification, NeverDropsMoreThanMaxSkippedBeamsInARow) {
  for (int max_skipped : {0, 2, 5, 9}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      SyntheticScanner scanner;
      scanner.noise_sigma = 0.010;
      scanner.seed = seed;
      const std::vector<float> ranges = scanner.scan({Shape::segment({3.0, -3.0}, {3.0, 3.0}),
                                                      Shape::circle({1.5, 1.0}, 0.3),
                                                      Shape::segment({-2.0, 2.0}, {0.5, 4.0})});
      PerceptionParams params;
      params.simplification.max_skipped = max_skipped;
      ScanPerception perception(params);
      const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
      ASSERT_GE(features.objects.size(), 3u);
      for (const ScanObject& object : features.objects) {
        EXPECT_LE(longestDroppedRun(features, object), static_cast<std::size_t>(max_skipped));
      }
    }
  }
}

TEST(Simplification, StraightWallKeepsOnlyWhatTheMaximumSkipForces) {
  SyntheticScanner scanner;
  const std::vector<float> ranges = scanner.scan({Shape::segment({2.0, -1.0}, {2.0, 1.0})});
  ScanPerception perception;
  const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
  ASSERT_EQ(features.objects.size(), 1u);
  const ScanObject& wall = features.objects[0];
  // Every (M + 1)-th beam, plus the two ends.
  const std::size_t expected = (wall.beams.size() - 1 + 5) / 6 + 1;
  EXPECT_NEAR(static_cast<double>(wall.polyline.size()), static_cast<double>(expected), 1.0);
  EXPECT_EQ(features.polyline_beams[wall.polyline.begin], features.segment_beams[wall.beams.begin]);
  EXPECT_EQ(features.polyline_beams[wall.polyline.end - 1], features.segment_beams[wall.beams.end - 1]);
}

TEST(Simplification, PaperModeWithoutLegLengthKeepsCornersOfANoiseFreeBox) {
  SyntheticScanner scanner;
  // A box corner pointing at the sensor, 2 m away.
  const Eigen::Vector2d corner(2.0, 0.0);
  const std::vector<float> ranges = scanner.scan({Shape::segment(corner, {2.3, -0.3}),
                                                  Shape::segment(corner, {2.3, 0.3})});
  PerceptionParams params;
  params.simplification.min_leg_length = 0.0;
  params.simplification.max_skipped = 1000;
  ScanPerception perception(params);
  const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
  ASSERT_EQ(features.objects.size(), 1u);
  const ScanObject& box = features.objects[0];
  // Without noise and without the cap, only the ends and the corner survive.
  ASSERT_EQ(box.polyline.size(), 3u);
  const Point2 kept = features.point(features.polyline_beams[box.polyline.begin + 1]);
  EXPECT_LT((kept.cast<double>() - corner).norm(), 0.01);
}

TEST(LineDistance, DistanceToVerticalAndSlantedLines) {
  EXPECT_NEAR(distanceToLine(Point2(3, 5), Point2(1, 0), Point2(1, 2)), 2.0, 1e-6);
  EXPECT_NEAR(distanceToLine(Point2(0, 1), Point2(0, 0), Point2(1, 1)), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(distanceToLine(Point2(4, 4), Point2(1, 1), Point2(1, 1)), std::sqrt(18.0), 1e-5);
}
