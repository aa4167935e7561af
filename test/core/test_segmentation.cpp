#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_scan.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Objects that hold at least one of the beams in [first, last].
std::set<std::size_t> objectsCovering(const ScanFeatures& features, std::uint32_t first, std::uint32_t last) {
  std::set<std::size_t> objects;
  for (std::size_t o = 0; o < features.objects.size(); ++o) {
    const IndexRange& beams = features.objects[o].beams;
    for (std::uint32_t i = beams.begin; i < beams.end; ++i) {
      const std::uint32_t beam = features.segment_beams[i];
      if (beam >= first && beam <= last) objects.insert(o);
    }
  }
  return objects;
}

/// A scan of a wall (its first and last beams, and gap_start, the beam straight ahead) and the
/// perception that makes features of it.
struct WallScene {
  SyntheticScanner scanner;
  std::vector<float> ranges;
  std::uint32_t first, last, gap_start;
  ScanPerception perception;
  WallScene(double noise, unsigned seed) {
    scanner.noise_sigma = noise;
    scanner.seed = seed;
    // A wall 2 m ahead, seen head-on, 1.6 m wide.
    ranges = scanner.scan({Shape::segment({2.0, -0.8}, {2.0, 0.8})});
    first = scanner.beamAt(std::atan2(-0.79, 2.0));
    last = scanner.beamAt(std::atan2(0.79, 2.0));
    gap_start = scanner.beamAt(0.0);
  }
  ScanView view() const { return ScanView(ranges, scanner.geometry); }
  /// The features of the scan as `ranges` now are.
  const ScanFeatures& perceive() { return perception.process(view()); }
};

}  // namespace

TEST(Segmentation, WallBrokenByTwoInvalidBeamsIsOneSegment) {
  WallScene scene(0.0, 1);
  scene.ranges[scene.gap_start] = kNaN;
  scene.ranges[scene.gap_start + 1] = std::numeric_limits<float>::infinity();
  const ScanFeatures& features = scene.perceive();
  ASSERT_EQ(features.objects.size(), 1u);
  EXPECT_EQ(features.objects[0].merged_gaps, 1u);
  EXPECT_EQ(objectsCovering(features, scene.first, scene.last).size(), 1u);
  std::uint32_t valid = 0;
  for (std::size_t beam = 0; beam < scene.ranges.size(); ++beam) valid += scene.view().isValid(beam);
  EXPECT_EQ(features.objects[0].beams.size(), valid);
}

TEST(Segmentation, WallBrokenByFiveBeamGapIsTwoSegments) {
  WallScene scene(0.0, 1);
  for (int i = 0; i < 5; ++i) scene.ranges[scene.gap_start + i] = kNaN;
  const ScanFeatures& features = scene.perceive();
  EXPECT_EQ(features.objects.size(), 2u);
  EXPECT_EQ(objectsCovering(features, scene.first, scene.last).size(), 2u);
}

TEST(Segmentation, WallBehindASmallNearObjectStaysOneSegmentWithTheObjectApart) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    WallScene scene(0.010, seed);
    // Three beams hit a thin post 1 m ahead of the wall.
    for (int i = 0; i < 3; ++i) scene.ranges[scene.gap_start + i] = 1.0f + 0.001f * i;
    const ScanFeatures& features = scene.perceive();
    ASSERT_EQ(features.objects.size(), 2u) << "seed " << seed;
    const auto wall = objectsCovering(features, scene.first, scene.gap_start - 1);
    ASSERT_EQ(wall.size(), 1u);
    EXPECT_EQ(objectsCovering(features, scene.gap_start + 3, scene.last), wall) << "seed " << seed;
    const auto post = objectsCovering(features, scene.gap_start, scene.gap_start + 2);
    ASSERT_EQ(post.size(), 1u);
    EXPECT_NE(*post.begin(), *wall.begin());
    EXPECT_EQ(features.objects[*post.begin()].beams.size(), 3u);
  }
}

TEST(Segmentation, GapBetweenSurfacesAtDifferentDepthsIsNotBridged) {
  SyntheticScanner scanner;
  // Two walls side by side, 0.3 m apart in depth, with two beams of no return between them.
  std::vector<float> ranges = scanner.scan({Shape::segment({2.0, -0.8}, {2.0, 0.0}),
                                            Shape::segment({2.3, 0.0}, {2.3, 0.8})});
  const std::uint32_t edge = scanner.beamAt(0.0);
  ranges[edge] = kNaN;
  ranges[edge + 1] = kNaN;
  ScanPerception perception;
  EXPECT_EQ(perception.process(ScanView(ranges, scanner.geometry)).objects.size(), 2u);
}

TEST(Segmentation, NoisyObliqueWallIsNotBrokenUp) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SyntheticScanner scanner;
    scanner.noise_sigma = 0.010;
    scanner.seed = seed;
    // A wall seen at 60 deg incidence, 1.5 to 4 m away.
    const std::vector<float> ranges = scanner.scan({Shape::segment({1.5, -0.5}, {4.0, 3.83})});
    ScanPerception perception;
    EXPECT_EQ(perception.process(ScanView(ranges, scanner.geometry)).objects.size(), 1u) << "seed " << seed;
  }
}

TEST(Segmentation, ObjectsAtDifferentDepthsAreSeparated) {
  SyntheticScanner scanner;
  const std::vector<float> ranges = scanner.scan({Shape::segment({3.0, -1.0}, {3.0, 1.0}),
                                                  Shape::segment({1.0, -0.1}, {1.0, 0.1})});
  ScanPerception perception;
  EXPECT_EQ(perception.process(ScanView(ranges, scanner.geometry)).objects.size(), 3u);
}

TEST(Segmentation, BreakpointThresholdGrowsWithRangeAndAngle) {
  SegmentationParams params;
  RangeNoiseModel noise;
  const double increment = degrees(0.25);
  const BreakpointThreshold one_beam(increment, params, noise), four_beams(4 * increment, params, noise);
  EXPECT_GT(one_beam(10.0), one_beam(2.0));
  EXPECT_GT(four_beams(2.0), one_beam(2.0));
  // At least the noise allowance for two ranges, and at 2 m well below 0.2 m.
  EXPECT_NEAR(one_beam(0.0), 3 * std::sqrt(2.0) * noise.sigma(0.0), 1e-12);
  EXPECT_NEAR(one_beam(2.0) - one_beam(0.0), 2.0 * std::sin(increment) / std::sin(params.break_grazing_angle - increment), 1e-12);
  EXPECT_LT(one_beam(2.0), 0.2);
  // Sigma follows the datasheet: 10 mm to 10 m, 30 mm at 30 m.
  EXPECT_DOUBLE_EQ(noise.sigma(5.0), 0.010);
  EXPECT_DOUBLE_EQ(noise.sigma(20.0), 0.020);
  EXPECT_DOUBLE_EQ(noise.sigma(40.0), 0.030);
}

// The group tracker and the centroid's corroboration ask only whether an object is small; the
// answer must be extent()'s, for a large object (left early) as for one at the limit.
TEST(ScanFeaturesExtent, ExtentWithinAgreesWithTheExtentAtEveryLimit) {
  WallScene wall(0.01, 3);
  const ScanFeatures& features = wall.perceive();
  const std::set<std::size_t> covering = objectsCovering(features, wall.first, wall.last);
  ASSERT_EQ(covering.size(), 1u);
  const ScanObject& object = features.objects[*covering.begin()];
  const double extent = features.extent(object);
  EXPECT_NEAR(extent, 1.58, 0.05);
  EXPECT_TRUE(features.extentWithin(object, extent));
  EXPECT_FALSE(features.extentWithin(object, std::nextafter(extent, 0.0)));
  EXPECT_FALSE(features.extentWithin(object, 0.45));
  EXPECT_TRUE(features.extentWithin(object, 2.0));
  for (double limit = 0.0; limit < 2.0; limit += 0.01)
    EXPECT_EQ(features.extentWithin(object, limit), extent <= limit) << limit;
}

// The tracker takes an object's position from the centroid perception leaves in it: the mean of
// the object's beam points.
TEST(ScanFeaturesCentroid, PerceptionLeavesTheMeanOfEachObjectsPoints) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  scanner.seed = 4;
  const std::vector<float> ranges =
      scanner.scan({Shape::segment({2.0, -0.8}, {2.0, 0.8}), Shape::circle({1.0, 1.2}, 0.15)});
  ScanPerception perception;
  const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
  ASSERT_GE(features.objects.size(), 2u);
  bool wall_found = false;
  for (const ScanObject& object : features.objects) {
    ASSERT_TRUE(object.centroid.allFinite());
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::uint32_t k = object.beams.begin; k < object.beams.end; ++k)
      sum += features.point(features.segment_beams[k]).cast<double>();
    const Eigen::Vector2d mean = sum / static_cast<double>(object.beams.size());
    EXPECT_NEAR((object.centroid - mean).norm(), 0.0, 1e-9);
    if (object.beams.size() > 100) {
      wall_found = true;
      EXPECT_NEAR(object.centroid.x(), 2.0, 0.01);
      EXPECT_NEAR(object.centroid.y(), 0.0, 0.05);
    }
  }
  EXPECT_TRUE(wall_found);
}

// Segmentation reads the beam statuses perception stored, and works them out from the ranges
// where there are none (features made by hand): the same objects either way.
TEST(Segmentation, SameObjectsWithAndWithoutStoredStatuses) {
  WallScene scene(0.01, 5);
  scene.ranges[scene.gap_start] = kNaN;
  scene.ranges[scene.first + 10] = std::numeric_limits<float>::infinity();
  const ScanFeatures& stored = scene.perceive();
  ScanFeatures without = stored;
  without.beam_status.clear();
  ScanSegmenter segmenter;
  segmenter.segment(scene.view(), SegmentationParams(), RangeNoiseModel(), without);
  ASSERT_EQ(without.objects.size(), stored.objects.size());
  for (std::size_t i = 0; i < stored.objects.size(); ++i) {
    EXPECT_EQ(without.objects[i].beams.begin, stored.objects[i].beams.begin);
    EXPECT_EQ(without.objects[i].beams.end, stored.objects[i].beams.end);
    EXPECT_EQ(without.objects[i].merged_gaps, stored.objects[i].merged_gaps);
  }
  EXPECT_EQ(without.segment_beams, stored.segment_beams);
}
