#include <gtest/gtest.h>

#include <limits>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_scan.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {
const float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const ScanGeometry kGeometry{static_cast<float>(-0.75 * M_PI), static_cast<float>(degrees(0.25)), 0.1f, 30.f};
}  // namespace

TEST(ScanView, ClassifiesBeamsFollowingRep117) {
  const std::vector<float> ranges = {1.f, kNaN, kInf, -kInf, 0.05f, 30.f, 45.f, 0.1f, 29.9f};
  ScanView view(ranges, kGeometry);
  ASSERT_EQ(view.size(), ranges.size());
  EXPECT_EQ(view.data(), ranges.data()) << "the view must not copy the ranges";
  EXPECT_EQ(view.status(0), BeamStatus::Valid);
  EXPECT_EQ(view.status(1), BeamStatus::Invalid);
  EXPECT_EQ(view.status(2), BeamStatus::NoReturn);
  EXPECT_EQ(view.status(3), BeamStatus::TooClose);
  EXPECT_EQ(view.status(4), BeamStatus::TooClose);
  EXPECT_EQ(view.status(5), BeamStatus::NoReturn);
  EXPECT_EQ(view.status(6), BeamStatus::NoReturn);
  EXPECT_EQ(view.status(7), BeamStatus::Valid);
  EXPECT_EQ(view.status(8), BeamStatus::Valid);
  EXPECT_NEAR(view.angle(4), kGeometry.angle_min + 4 * kGeometry.angle_increment, 1e-6);
}

TEST(ScanInputs, InvalidBeamsAreNeverPoints) {
  SyntheticScanner scanner;
  std::vector<float> ranges = scanner.scan({Shape::segment({2.0, -1.0}, {2.0, 1.0})});
  const std::uint32_t middle = scanner.beamAt(0.0);
  const float bad[] = {kNaN, kInf, -kInf, 0.01f, 31.f};
  for (int i = 0; i < 5; ++i) ranges[middle - 20 + 10 * i] = bad[i];
  ScanPerception perception;
  const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
  for (int i = 0; i < 5; ++i) {
    const std::uint32_t beam = middle - 20 + 10 * i;
    EXPECT_FALSE(features.points[beam].allFinite());
    for (std::uint32_t b : features.segment_beams) EXPECT_NE(b, beam);
  }
  for (const SignificantPoint& point : features.significant_points) {
    EXPECT_TRUE(point.position.allFinite());
  }
}

TEST(ScanInputs, AllNaNAndAllInfScansHaveNoObjects) {
  ScanPerception perception;
  const std::vector<float> nan_ranges(1081, kNaN), inf_ranges(1081, kInf), minus_inf(1081, -kInf);
  EXPECT_TRUE(perception.process(ScanView(nan_ranges, kGeometry)).objects.empty());
  EXPECT_TRUE(perception.process(ScanView(inf_ranges, kGeometry)).objects.empty());
  EXPECT_TRUE(perception.process(ScanView(minus_inf, kGeometry)).objects.empty());
  EXPECT_EQ(perception.features().points.size(), 1081u);
}

TEST(ScanInputs, ZeroAndSingleBeamScans) {
  ScanPerception perception;
  const std::vector<float> none;
  EXPECT_TRUE(perception.process(ScanView(none, kGeometry)).objects.empty());
  EXPECT_TRUE(perception.features().points.empty());
  const std::vector<float> one = {2.f};
  // Objects need min_object_beams (2) beams by default...
  EXPECT_TRUE(perception.process(ScanView(one, kGeometry)).objects.empty());
  // ...and with 1, the single beam is an object with one apparent outline point (nothing is known
  // beyond it on either side).
  PerceptionParams params;
  params.segmentation.min_object_beams = 1;
  perception.setParams(params);
  const ScanFeatures& features = perception.process(ScanView(one, kGeometry));
  ASSERT_EQ(features.objects.size(), 1u);
  ASSERT_EQ(features.significant_points.size(), 1u);
  EXPECT_TRUE(features.significant_points[0].apparent);
  EXPECT_NEAR(features.significant_points[0].position.norm(), 2.f, 1e-6);
}

TEST(ScanInputs, HundredThousandBeamScan) {
  SyntheticScanner scanner;
  scanner.beams = 100000;
  scanner.geometry.angle_increment = static_cast<float>(degrees(270.0) / (scanner.beams - 1));
  const std::vector<Shape> scene = {Shape::segment({2.0, -2.0}, {2.0, 2.0}), Shape::circle({0.5, -1.5}, 0.3)};
  ScanPerception perception;
  {
    const std::vector<float> ranges = scanner.scan(scene);
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    EXPECT_EQ(features.points.size(), 100000u);
    ASSERT_EQ(features.objects.size(), 2u);
    for (const ScanObject& object : features.objects) {
      EXPECT_LT(6 * object.polyline.size(), object.beams.size() + 12);
    }
    // The circle (first in the scan) has an eccentric point, the wall only its two ends.
    EXPECT_EQ(features.objects[0].significant_points.size(), 3u);
    EXPECT_EQ(features.objects[1].significant_points.size(), 2u);
  }
  // With 10 mm of noise, a thousand times the beam spacing, every beam still ends up a valid point
  // of some object or is dropped as an isolated return, and outline points stay on beams.
  scanner.noise_sigma = 0.01;
  const std::vector<float> ranges = scanner.scan(scene);
  const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
  std::size_t valid = 0;
  for (std::size_t beam = 0; beam < ranges.size(); ++beam) valid += ScanView(ranges, scanner.geometry).isValid(beam);
  EXPECT_GT(valid, 30000u);
  EXPECT_GT(features.segment_beams.size(), 8 * valid / 10);
  for (const SignificantPoint& point : features.significant_points) {
    if (point.kind != SignificantPointKind::InnerCorner) EXPECT_EQ(point.position, features.point(point.beam));
  }
}

TEST(ScanInputs, MalformedGeometryGivesAReasonAndAnEmptyResult) {
  const std::vector<float> ranges(100, 2.f);
  ScanGeometry zero = kGeometry, negative = kGeometry, nan_angle = kGeometry, bad_limits = kGeometry,
               too_wide = kGeometry;
  zero.angle_increment = 0.f;
  negative.angle_increment = -0.01f;
  nan_angle.angle_min = kNaN;
  bad_limits.range_max = 0.f;
  too_wide.angle_increment = 0.1f;
  EXPECT_TRUE(describeScanProblem(kGeometry, ranges.size()).empty());
  ScanPerception perception;
  for (const ScanGeometry& geometry : {zero, negative, nan_angle, bad_limits, too_wide}) {
    EXPECT_FALSE(describeScanProblem(geometry, ranges.size()).empty());
    EXPECT_TRUE(perception.process(ScanView(ranges, geometry)).objects.empty());
  }
}

TEST(ScanInputs, ChangingScanSizeAndGeometryBetweenScans) {
  ScanPerception perception;
  SyntheticScanner utm;
  SyntheticScanner urg;
  urg.beams = 681;
  urg.geometry.angle_min = static_cast<float>(degrees(-119.5));
  urg.geometry.angle_increment = static_cast<float>(degrees(239.0 / 680.0));
  const std::vector<Shape> wall = {Shape::segment({2.0, -1.0}, {2.0, 1.0})};
  for (const SyntheticScanner* scanner : {&utm, &urg, &utm}) {
    const std::vector<float> ranges = scanner->scan(wall);
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner->geometry));
    ASSERT_EQ(features.objects.size(), 1u);
    for (const SignificantPoint& point : features.significant_points) {
      EXPECT_NEAR(point.position.x(), 2.0, 1e-3);  // directions were recomputed for this geometry
    }
  }
}
