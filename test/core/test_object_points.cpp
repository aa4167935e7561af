#include <gtest/gtest.h>

#include <limits>
#include <type_traits>

#include "laser_moving_obstacles/core/object_points.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_scan.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

/// Visits the only object of a wall's scan and checks that the visitor sees its points and beams
/// in the order of segment_beams. Returns whether it was visited as one run of beams.
bool visitsTheObjectsPointsInOrder(const std::vector<float>& ranges, const ScanGeometry& geometry) {
  ScanPerception perception;
  const ScanFeatures& features = perception.process(ScanView(ranges, geometry));
  EXPECT_EQ(features.objects.size(), 1u);
  if (features.objects.size() != 1u) return false;
  const ScanObject& object = features.objects[0];
  bool consecutive = false;
  std::size_t visits = 0;
  visitObjectPoints(features, object, [&](auto points) {
    ++visits;
    consecutive = std::is_same<decltype(points), ConsecutivePoints>::value;
    for (std::size_t k = 0; k < object.beams.size(); ++k) {
      const std::uint32_t beam = features.segment_beams[object.beams.begin + k];
      EXPECT_EQ(points.beam(k), beam) << "k " << k;
      EXPECT_EQ(&points[k], &features.points[beam]) << "k " << k;
    }
  });
  EXPECT_EQ(visits, 1u);
  return consecutive;
}

}  // namespace

TEST(ObjectPoints, AnObjectOfOneRunIsVisitedAsConsecutivePointsAndOneMergedAcrossAGapThroughItsBeams) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.005;
  const std::vector<Shape> wall = {Shape::segment({2.0, -0.8}, {2.0, 0.8})};
  std::vector<float> ranges = scanner.scan(wall);
  EXPECT_TRUE(visitsTheObjectsPointsInOrder(ranges, scanner.geometry));

  const std::size_t gap = scanner.beamAt(0.1);
  ranges[gap] = ranges[gap + 1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(visitsTheObjectsPointsInOrder(ranges, scanner.geometry));
}
