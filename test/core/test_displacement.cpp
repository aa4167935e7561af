#include <gtest/gtest.h>

#include <cmath>

#include "feature_builder.h"
#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"

namespace laser_moving_obstacles {
namespace {

using namespace testing_support;

constexpr double kTolerance = 1e-6;  // m; the features hold float coordinates

PairEnd end(double x, double y, bool apparent = false) {
  PairEnd e;
  e.position = Eigen::Vector2d(x, y);
  e.apparent = apparent;
  return e;
}

TEST(Displacement, ProjectionIsTheFootOfThePerpendicular) {
  const Eigen::Vector2d foot = projectOntoLine({1.0, 1.0}, {0.0, 0.0}, {2.0, 0.0});
  EXPECT_NEAR(foot.x(), 1.0, 1e-12);
  EXPECT_NEAR(foot.y(), 0.0, 1e-12);
  const Eigen::Vector2d vertical = projectOntoLine({3.0, 5.0}, {1.0, -1.0}, {1.0, 4.0});
  EXPECT_NEAR(vertical.x(), 1.0, 1e-12);
  EXPECT_NEAR(vertical.y(), 5.0, 1e-12);
  const Eigen::Vector2d degenerate = projectOntoLine({3.0, 5.0}, {1.0, 2.0}, {1.0, 2.0});
  EXPECT_EQ(degenerate, Eigen::Vector2d(1.0, 2.0));
}

TEST(Displacement, RealPairIsTheDifferenceOfItsPoints) {  // eq. 11
  const auto d = pairDisplacement(end(1.0, 2.0), end(1.25, 1.5));
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->x(), 0.25, 1e-12);
  EXPECT_NEAR(d->y(), -0.5, 1e-12);
}

TEST(Displacement, ApparentPointSlidingAlongItsObjectHasNone) {  // eq. 12, v2 apparent
  // A wall along y = 2 whose visible end, cut by an occluder, slides 0.3 m along it.
  PairEnd v1 = end(1.0, 2.0, true);
  v1.adjacent = Eigen::Vector2d(4.0, 2.0);
  const auto still = pairDisplacement(v1, end(1.3, 2.0, true));
  ASSERT_TRUE(still.has_value());
  EXPECT_NEAR(still->norm(), 0.0, 1e-12);
  // The same wall moved 0.1 m away while the cut slid: only the 0.1 m across the wall counts.
  const auto moved = pairDisplacement(v1, end(1.3, 2.1, true));
  ASSERT_TRUE(moved.has_value());
  EXPECT_NEAR(moved->x(), 0.0, 1e-12);
  EXPECT_NEAR(moved->y(), 0.1, 1e-12);
}

TEST(Displacement, PreviousApparentPointIsProjectedOntoTheCurrentLine) {  // eq. 12, v1 apparent
  PairEnd v2 = end(1.2, 2.05);
  v2.adjacent = Eigen::Vector2d(4.0, 2.05);
  const auto d = pairDisplacement(end(1.0, 2.0, true), v2);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->x(), 0.0, 1e-12);  // o = (1, 2.05), P = o - v1
  EXPECT_NEAR(d->y(), 0.05, 1e-12);
}

TEST(Displacement, ApparentDisplacementMatchesTheGeometryOfFig22OnObliqueLines) {
  // For any line, the displacement is perpendicular to it and as long as the apparent point's
  // distance from it (computed here with a cross product, independently of the projection).
  for (double angle = 0.1; angle < M_PI; angle += 0.37) {
    const Eigen::Vector2d a(0.7, -1.3), direction(std::cos(angle), std::sin(angle));
    PairEnd v1 = end(a.x(), a.y(), false);
    v1.adjacent = a + 2.5 * direction;
    const Eigen::Vector2d apparent = a + 0.8 * direction + Eigen::Vector2d(-0.3, 0.45);
    const auto d = pairDisplacement(v1, end(apparent.x(), apparent.y(), true));
    ASSERT_TRUE(d.has_value());
    const Eigen::Vector2d r = apparent - a;
    const double signed_distance = direction.x() * r.y() - direction.y() * r.x();
    EXPECT_NEAR(d->dot(direction), 0.0, 1e-12);
    EXPECT_NEAR(d->norm(), std::fabs(signed_distance), 1e-12);
    EXPECT_NEAR((apparent - *d - a).dot(Eigen::Vector2d(-direction.y(), direction.x())), 0.0, 1e-12);
  }
}

TEST(Displacement, ApparentPointWithoutALineGivesNothing) {
  EXPECT_FALSE(pairDisplacement(end(0.0, 0.0), end(0.1, 0.0, true)).has_value());
  EXPECT_FALSE(pairDisplacement(end(0.0, 0.0, true), end(0.1, 0.0)).has_value());
}

/// Two hand-made scans, the objects `before` seen from `sensor_before` and `after` seen from
/// sensor_before * `motion`, and the matching and displacement estimation between them.
struct Scene {
  Scene(const std::vector<WorldObject>& before, const std::vector<WorldObject>& after,
        const Pose2& sensor_before = Pose2(), const Pose2& sensor_motion = Pose2())
      : previous(makeFeatures(before, sensor_before)),
        current(makeFeatures(after, sensor_before * sensor_motion)),
        motion(sensor_motion) {}

  /// The previous scan's significant points paired with the current scan's (gate 0.5 m).
  const std::vector<SignificantPointPair>& match() {
    return matcher.match(previous.significant_points, motion, current.significant_points, 0.5, PointRoles::Same);
  }
  /// The displacement of each current object by `pairs` (of the last match()), given MotionSupport's flags.
  const std::vector<ObjectDisplacement>& estimate(const std::vector<SignificantPointPair>& pairs,
                                                  const std::vector<std::uint8_t>* previous_support = nullptr,
                                                  const std::vector<std::uint8_t>* current_support = nullptr) {
    return estimator.estimate(previous.significant_points, matcher.movedPrevious(), current, pairs,
                              previous_support, current_support);
  }
  /// The displacement of each current object, the scans matched again.
  const std::vector<ObjectDisplacement>& estimate() { return estimate(match()); }

  ScanFeatures previous, current;
  Pose2 motion;
  SignificantPointMatcher matcher;
  DisplacementEstimator estimator;
};

TEST(ObjectDisplacementTest, MovedAndUnmovedObjectsWhileTheRobotMoves) {  // eq. 15
  const WorldObject box = realObject({{2.0, 1.0}, {2.5, 1.0}, {2.5, 1.6}});
  const WorldObject pillar = realObject({{-1.0, 3.0}, {-0.6, 3.1}});
  const Pose2 before(1.0, -2.0, 0.3), motion(0.12, 0.03, -0.05);
  const Eigen::Vector2d box_motion(0.15, -0.08);  // fixed frame
  Scene scene({box, pillar}, {translated(box, box_motion), pillar}, before, motion);
  const auto& displacements = scene.estimate();
  ASSERT_EQ(displacements.size(), 2u);
  const Eigen::Vector2d expected = (before * motion).inverse().rotate(box_motion);  // current frame
  EXPECT_EQ(displacements[0].pairs, 3u);
  EXPECT_EQ(displacements[0].real_pairs, 3u);
  EXPECT_NEAR(displacements[0].mean.x(), expected.x(), kTolerance);
  EXPECT_NEAR(displacements[0].mean.y(), expected.y(), kTolerance);
  EXPECT_NEAR(displacements[0].robust.x(), expected.x(), kTolerance);
  EXPECT_NEAR(displacements[0].robust.y(), expected.y(), kTolerance);
  EXPECT_EQ(displacements[1].pairs, 2u);
  EXPECT_NEAR(displacements[1].mean.norm(), 0.0, kTolerance);
}

TEST(ObjectDisplacementTest, RobustDisplacementIgnoresAPointWanderingAlongTheOutline) {
  // A round pillar: its two outline points stay, the point between them slides 8 cm along the arc.
  const WorldObject before = realObject({{2.0, 0.0}, {1.9, 0.2}, {2.0, 0.4}});
  const WorldObject after = realObject({{2.0, 0.0}, {1.93, 0.28}, {2.0, 0.4}});
  Scene scene({before}, {after});
  const auto& d = scene.estimate();
  EXPECT_NEAR(d[0].mean.x(), 0.03 / 3.0, kTolerance);  // eq. 15 feels it
  EXPECT_NEAR(d[0].mean.y(), 0.08 / 3.0, kTolerance);
  EXPECT_NEAR(d[0].robust.norm(), 0.0, kTolerance);   // the median does not
}

TEST(ObjectDisplacementTest, OcclusionShadowOnAWallIsNotADisplacement) {
  // An L-shaped wall whose first outline point is cut by a person walking in front of it: the cut
  // slides 0.4 m along the wall. The line must be the wall leg the cut slides on (towards higher
  // beams, to the corner), not the line to the far end of the other leg.
  const WorldObject before = {{{1.0, 2.0}, true}, {{3.0, 2.0}, false}, {{3.0, 4.0}, false}};
  const WorldObject after = {{{1.4, 2.0}, true}, {{3.0, 2.0}, false}, {{3.0, 4.0}, false}};
  Scene scene({before}, {after});
  const auto& displacements = scene.estimate();
  ASSERT_EQ(displacements.size(), 1u);
  EXPECT_EQ(displacements[0].pairs, 3u);
  EXPECT_EQ(displacements[0].real_pairs, 2u);
  EXPECT_NEAR(displacements[0].mean.norm(), 0.0, kTolerance);

  // A last outline point slides the other way: its line is the leg towards lower beams.
  const WorldObject mirror_before = {{{3.0, 4.0}, false}, {{3.0, 2.0}, false}, {{1.0, 2.0}, true}};
  const WorldObject mirror_after = {{{3.0, 4.0}, false}, {{3.0, 2.0}, false}, {{1.3, 2.0}, true}};
  scene.previous = makeFeatures({mirror_before});
  scene.current = makeFeatures({mirror_after});
  EXPECT_NEAR(scene.estimate()[0].mean.norm(), 0.0, kTolerance);
}

TEST(ObjectDisplacementTest, RealPointsOfAMovingObjectKeepTheirFullDisplacement) {
  // The same L-shaped object translated: real points move by the translation, the apparent one
  // only by its component across its leg; real_mean is eq. 15 over the real pairs alone.
  const WorldObject before = {{{1.0, 2.0}, true}, {{3.0, 2.0}, false}, {{3.0, 4.0}, false}};
  const Eigen::Vector2d step(0.1, 0.1);
  Scene scene({before}, {translated(before, step)});
  const auto& d = scene.estimate();
  EXPECT_NEAR(d[0].real_mean.x(), 0.1, kTolerance);
  EXPECT_NEAR(d[0].real_mean.y(), 0.1, kTolerance);
  EXPECT_NEAR(d[0].mean.x(), (0.1 + 0.1 + 0.0) / 3.0, kTolerance);  // apparent pair: (0, 0.1)
  EXPECT_NEAR(d[0].mean.y(), (0.1 + 0.1 + 0.1) / 3.0, kTolerance);
  EXPECT_NEAR(d[0].robust.x(), 0.1, kTolerance);  // the median of the real pairs
  EXPECT_NEAR(d[0].robust.y(), 0.1, kTolerance);
  EXPECT_EQ(d[0].supported_pairs, d[0].real_pairs);  // without MotionSupport: the real pairs
}

TEST(ObjectDisplacementTest, ApparentPairsCountAsSupportedOnlyWhereMotionSupportSaysSo) {
  const WorldObject before = {{{1.0, 2.0}, true}, {{3.0, 2.0}, false}, {{3.0, 4.0}, false}};
  Scene scene({before}, {translated(before, Eigen::Vector2d(0.1, 0.1))});
  const auto& pairs = scene.match();
  const std::vector<std::uint8_t> all(3, 1), real_only = {0, 1, 1}, wrong_size(2, 1);
  // The apparent end supports motion in both scans: all three pairs count.
  EXPECT_EQ(scene.estimate(pairs, &all, &all)[0].supported_pairs, 3u);
  // In one scan only: that pair does not.
  EXPECT_EQ(scene.estimate(pairs, &all, &real_only)[0].supported_pairs, 2u);
  // Flags of another scan's size are ignored: the real pairs.
  const auto& d = scene.estimate(pairs, &wrong_size, &all);
  EXPECT_EQ(d[0].supported_pairs, 2u);
  // Support changes no displacement.
  EXPECT_NEAR(d[0].robust.x(), 0.1, kTolerance);
  EXPECT_EQ(d[0].real_pairs, 2u);
}

}  // namespace
}  // namespace laser_moving_obstacles
