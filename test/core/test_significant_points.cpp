#include <gtest/gtest.h>

#include <limits>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_scan.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

std::vector<SignificantPoint> pointsOfKind(const ScanFeatures& features, SignificantPointKind kind) {
  std::vector<SignificantPoint> found;
  for (const SignificantPoint& point : features.significant_points) {
    if (point.kind == kind) found.push_back(point);
  }
  return found;
}

/// The object holding a beam, or -1.
int objectOfBeam(const ScanFeatures& features, std::uint32_t beam) {
  for (std::size_t o = 0; o < features.objects.size(); ++o) {
    const IndexRange& beams = features.objects[o].beams;
    for (std::uint32_t i = beams.begin; i < beams.end; ++i) {
      if (features.segment_beams[i] == beam) return static_cast<int>(o);
    }
  }
  return -1;
}

}  // namespace

TEST(SignificantPoints, BoxCornerAt45DegreesGivesExactlyOneInnerPointAtTheCorner) {
  // A 0.5 m box seen corner-first: both faces at 45 deg to the beam through the corner.
  const Eigen::Vector2d corner(2.0, 0.0);
  const double side = 0.5 / std::sqrt(2.0);
  for (unsigned seed = 1; seed <= 30; ++seed) {
    SyntheticScanner scanner;
    scanner.noise_sigma = 0.010;
    scanner.seed = seed;
    const std::vector<float> ranges =
        scanner.scan({Shape::segment(corner, corner + Eigen::Vector2d(side, -side)),
                      Shape::segment(corner, corner + Eigen::Vector2d(side, side))});
    ScanPerception perception;
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    ASSERT_EQ(features.objects.size(), 1u) << "seed " << seed;
    const auto corners = pointsOfKind(features, SignificantPointKind::InnerCorner);
    ASSERT_EQ(corners.size(), 1u) << "seed " << seed;
    EXPECT_LT((corners[0].position.cast<double>() - corner).norm(), 0.03) << "seed " << seed;
    EXPECT_FALSE(corners[0].apparent);
    EXPECT_TRUE(pointsOfKind(features, SignificantPointKind::Eccentric).empty());
    EXPECT_EQ(features.objects[0].significant_points.size(), 3u);
  }
}

TEST(SignificantPoints, BoxCornerSeenAcrossAGapInOneFaceKeepsItsOneInnerPoint) {
  // The box above with a beam of one face lost: the face is merged across the gap (eq. 1), and
  // the object's beams are no longer one run. Its polyline and corner must not notice.
  const Eigen::Vector2d corner(2.0, 0.0);
  const double side = 0.5 / std::sqrt(2.0);
  const Eigen::Vector2d on_face = corner + 0.6 * Eigen::Vector2d(side, side);
  for (unsigned seed = 1; seed <= 30; ++seed) {
    SyntheticScanner scanner;
    scanner.noise_sigma = 0.005;  // within which the gap is always bridged
    scanner.seed = seed;
    std::vector<float> ranges =
        scanner.scan({Shape::segment(corner, corner + Eigen::Vector2d(side, -side)),
                      Shape::segment(corner, corner + Eigen::Vector2d(side, side))});
    const std::uint32_t gap = scanner.beamAt(std::atan2(on_face.y(), on_face.x()));
    ranges[gap] = std::numeric_limits<float>::quiet_NaN();
    ScanPerception perception;
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    ASSERT_EQ(features.objects.size(), 1u) << "seed " << seed;
    const ScanObject& box = features.objects[0];
    EXPECT_EQ(box.merged_gaps, 1u);
    for (std::uint32_t v = box.polyline.begin; v < box.polyline.end; ++v) {
      EXPECT_NE(features.polyline_beams[v], gap) << "seed " << seed;
    }
    const auto corners = pointsOfKind(features, SignificantPointKind::InnerCorner);
    ASSERT_EQ(corners.size(), 1u) << "seed " << seed;
    EXPECT_LT((corners[0].position.cast<double>() - corner).norm(), 0.03) << "seed " << seed;
    EXPECT_EQ(box.significant_points.size(), 3u) << "seed " << seed;
  }
}

TEST(SignificantPoints, PartlyHiddenObjectHasApparentPointOnTheHiddenSideOnly) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.005;
  // A wall 3 m away, partly hidden by a post of 0.1 m radius 1.5 m away.
  const std::vector<float> ranges = scanner.scan({Shape::segment({3.0, -1.0}, {3.0, 1.0}),
                                                  Shape::circle({1.5, 0.3}, 0.1)});
  ScanPerception perception;
  const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
  ASSERT_EQ(features.objects.size(), 3u);
  const int lower_wall = objectOfBeam(features, scanner.beamAt(std::atan2(-0.5, 3.0)));
  const int post = objectOfBeam(features, scanner.beamAt(std::atan2(0.3, 1.5)));
  const int upper_wall = objectOfBeam(features, scanner.beamAt(std::atan2(0.9, 3.0)));
  ASSERT_GE(lower_wall, 0);
  ASSERT_GE(post, 0);
  ASSERT_GE(upper_wall, 0);
  EXPECT_EQ(lower_wall, 0);
  EXPECT_EQ(post, 1);
  EXPECT_EQ(upper_wall, 2);
  auto outline = [&](int object, SignificantPointKind kind) {
    const IndexRange& points = features.objects[object].significant_points;
    for (std::uint32_t i = points.begin; i < points.end; ++i) {
      if (features.significant_points[i].kind == kind) return features.significant_points[i];
    }
    ADD_FAILURE() << "object " << object << " has no outline point of that kind";
    return SignificantPoint{};
  };
  // The wall's free ends see past it (no return): real. Its ends next to the post: apparent.
  EXPECT_FALSE(outline(lower_wall, SignificantPointKind::FirstOutline).apparent);
  EXPECT_TRUE(outline(lower_wall, SignificantPointKind::LastOutline).apparent);
  EXPECT_TRUE(outline(upper_wall, SignificantPointKind::FirstOutline).apparent);
  EXPECT_FALSE(outline(upper_wall, SignificantPointKind::LastOutline).apparent);
  // The post stands in front of the wall: both its ends are real.
  EXPECT_FALSE(outline(post, SignificantPointKind::FirstOutline).apparent);
  EXPECT_FALSE(outline(post, SignificantPointKind::LastOutline).apparent);
  // What hides the wall's apparent ends is the post's edge beam right beside each; real ends
  // have no occluder.
  const SignificantPoint lower_end = outline(lower_wall, SignificantPointKind::LastOutline);
  const SignificantPoint upper_end = outline(upper_wall, SignificantPointKind::FirstOutline);
  EXPECT_EQ(objectOfBeam(features, lower_end.occluder_beam), post);
  EXPECT_EQ(objectOfBeam(features, upper_end.occluder_beam), post);
  EXPECT_EQ(lower_end.occluder_beam, lower_end.beam + 1);
  EXPECT_EQ(upper_end.occluder_beam, upper_end.beam - 1);
  EXPECT_EQ(outline(lower_wall, SignificantPointKind::FirstOutline).occluder_beam, kNoBeam);
  EXPECT_EQ(outline(post, SignificantPointKind::FirstOutline).occluder_beam, kNoBeam);
}

TEST(SignificantPoints, CircleGetsAnEccentricPointFacingTheSensor) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SyntheticScanner scanner;
    scanner.noise_sigma = 0.010;
    scanner.seed = seed;
    const std::vector<float> ranges = scanner.scan({Shape::circle({2.0, 0.0}, 0.5)});
    ScanPerception perception;
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    ASSERT_EQ(features.objects.size(), 1u);
    const auto eccentric = pointsOfKind(features, SignificantPointKind::Eccentric);
    ASSERT_EQ(eccentric.size(), 1u) << "seed " << seed;
    EXPECT_TRUE(pointsOfKind(features, SignificantPointKind::InnerCorner).empty()) << "seed " << seed;
    // The farthest point from the chord lies on the side of the circle facing the sensor.
    EXPECT_LT((eccentric[0].position.cast<double>() - Eigen::Vector2d(1.5, 0.0)).norm(), 0.1) << "seed " << seed;
  }
}

TEST(SignificantPoints, StraightWallHasOnlyItsTwoOutlinePoints) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    SyntheticScanner scanner;
    scanner.noise_sigma = 0.010;
    scanner.seed = seed;
    const std::vector<float> ranges = scanner.scan({Shape::segment({2.0, -1.5}, {2.0, 1.5})});
    ScanPerception perception;
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    ASSERT_EQ(features.objects.size(), 1u);
    ASSERT_EQ(features.significant_points.size(), 2u) << "seed " << seed;
    EXPECT_EQ(features.significant_points[0].kind, SignificantPointKind::FirstOutline);
    EXPECT_EQ(features.significant_points[1].kind, SignificantPointKind::LastOutline);
    EXPECT_FALSE(features.significant_points[0].apparent);
    EXPECT_FALSE(features.significant_points[1].apparent);
  }
}

TEST(SignificantPoints, OutlineNeighbourhoodFollowsRep117) {
  ScanGeometry geometry{0.f, 0.01f, 0.1f, 10.f};
  SignificantPointParams params;
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Beam 6 is the outline point at 2 m; beams 1-5 before it are its neighbourhood.
  auto first_outline_apparent = [&](std::vector<float> before) {
    std::vector<float> ranges = before;
    ranges.push_back(2.0f);
    ranges.push_back(2.0f);
    return findOutlineNeighbour(ScanView(ranges, geometry), static_cast<std::uint32_t>(before.size()), -1, params)
               .kind != OutlineNeighbour::Farther;
  };
  EXPECT_FALSE(first_outline_apparent({1, 1, 1, 1, inf}));      // no return beyond it: real
  EXPECT_FALSE(first_outline_apparent({1, 1, 1, 1, 3}));        // the background beyond it: real
  EXPECT_FALSE(first_outline_apparent({1, 1, 1, 1, 20.f}));     // beyond range_max: no return, real
  EXPECT_TRUE(first_outline_apparent({1, 1, 1, 1, 1}));         // all nearer: apparent
  EXPECT_TRUE(first_outline_apparent({3, 3, 3, 1, 1}));         // a thin occluder right beside it: apparent
  EXPECT_FALSE(first_outline_apparent({1, 1, 3, nan, nan}));    // past unknown beams, farther: real
  EXPECT_TRUE(first_outline_apparent({3, 3, 0.05f, nan, nan})); // past unknown beams, too close: apparent
  EXPECT_TRUE(first_outline_apparent({1, 1, -inf, 0.05f, 1}));  // too close counts as nearer
  EXPECT_TRUE(first_outline_apparent({nan, nan, nan, nan, nan}));  // nothing known: apparent
  EXPECT_TRUE(first_outline_apparent({}));                       // cut by the field of view
  EXPECT_TRUE(first_outline_apparent({3.f, nan, nan, nan, nan, nan}));  // farther, but 6 beams away
}

TEST(SignificantPoints, EndOfAGrazingWallCutByTheBreakpointIsApparent) {
  // A wall along y = 0.5 seen ever more obliquely: beyond about 10 deg of grazing angle the
  // neighbouring beams land farther apart than the breakpoint threshold and the segment ends,
  // although the wall goes on. That cut moves with the sensor, so it is not where the wall ends:
  // apparent. The wall's true near end, with nothing beyond it, is real.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    SyntheticScanner scanner;
    scanner.noise_sigma = 0.005;
    scanner.seed = seed;
    const std::vector<float> ranges = scanner.scan({Shape::segment({0.3, 0.5}, {25.0, 0.5})});
    ScanPerception perception;
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    ASSERT_GE(features.objects.size(), 1u);
    const ScanObject& near_part = features.objects.back();  // the wall's first beams are its last in scan order
    const SignificantPoint& first = features.significant_points[near_part.significant_points.begin];
    const SignificantPoint& last = features.significant_points[near_part.significant_points.end - 1];
    const SignificantPoint& near_end = first.position.x() < last.position.x() ? first : last;
    const SignificantPoint& cut = first.position.x() < last.position.x() ? last : first;
    EXPECT_NEAR(near_end.position.x(), 0.3, 0.05);
    EXPECT_FALSE(near_end.apparent) << "seed " << seed;
    EXPECT_GT(cut.position.x(), 1.5);
    EXPECT_TRUE(cut.apparent) << "seed " << seed << ", cut at x = " << cut.position.x();
  }
}
