#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "feature_builder.h"
#include "laser_moving_obstacles/core/correspondence.h"

namespace laser_moving_obstacles {
namespace {

using testing_support::makeFeatures;
using testing_support::realObject;

std::vector<SignificantPoint> pointsAt(const std::vector<Eigen::Vector2d>& positions) {
  return makeFeatures({realObject(positions)}).significant_points;
}

/// Fig. 21 without a tree: every (current, previous) pair among each current point's two nearest,
/// sorted by distance, accepted while both points are free.
std::vector<SignificantPointPair> referenceMatch(const std::vector<Point2>& previous,
                                                 const std::vector<SignificantPoint>& current,
                                                 double gate) {
  std::vector<SignificantPointPair> candidates;
  for (std::size_t c = 0; c < current.size(); ++c) {
    std::vector<std::pair<float, std::uint32_t>> by_distance;
    for (std::size_t p = 0; p < previous.size(); ++p)
      by_distance.push_back({(previous[p] - current[c].position).norm(), static_cast<std::uint32_t>(p)});
    std::sort(by_distance.begin(), by_distance.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(2, by_distance.size()); ++k)
      if (by_distance[k].first <= gate)
        candidates.push_back({by_distance[k].second, static_cast<std::uint32_t>(c), by_distance[k].first});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const SignificantPointPair& a, const SignificantPointPair& b) {
                     return a.distance < b.distance;
                   });
  std::vector<bool> previous_used(previous.size()), current_used(current.size());
  std::vector<SignificantPointPair> pairs;
  for (const SignificantPointPair& pair : candidates) {
    if (previous_used[pair.previous] || current_used[pair.current]) continue;
    previous_used[pair.previous] = current_used[pair.current] = true;
    pairs.push_back(pair);
  }
  return pairs;
}

TEST(SignificantPointMatcher, StaticPointsPairWithThemselves) {
  const auto points = pointsAt({{1.0, 0.0}, {2.0, 1.0}, {0.5, -3.0}, {-4.0, 2.0}});
  SignificantPointMatcher matcher;
  const auto& pairs = matcher.match(points, Pose2(), points, 0.5, PointRoles::Any);
  ASSERT_EQ(pairs.size(), points.size());
  for (const SignificantPointPair& pair : pairs) {
    EXPECT_EQ(pair.previous, pair.current);
    EXPECT_NEAR(pair.distance, 0.0, 1e-6);
  }
}

TEST(SignificantPointMatcher, PreviousPointsAreMovedIntoTheCurrentFrameByTheOdometry) {
  // A static world seen before and after the sensor moved by `motion`.
  const Pose2 before(0.0, 0.0, 0.0);
  const Pose2 motion(0.8, -0.3, 0.4);
  const auto world = realObject({{3.0, 1.0}, {3.0, 2.5}, {1.5, 2.5}, {-2.0, 4.0}});
  const auto previous = makeFeatures({world}, before).significant_points;
  const auto current = makeFeatures({world}, before * motion).significant_points;
  SignificantPointMatcher matcher;
  const auto& pairs = matcher.match(previous, motion, current, 0.05, PointRoles::Any);
  ASSERT_EQ(pairs.size(), current.size());
  for (const SignificantPointPair& pair : pairs) EXPECT_EQ(pair.previous, pair.current);
  for (std::size_t i = 0; i < current.size(); ++i) {
    EXPECT_NEAR(matcher.movedPrevious()[i].x(), current[i].position.x(), 1e-5);
    EXPECT_NEAR(matcher.movedPrevious()[i].y(), current[i].position.y(), 1e-5);
  }
}

TEST(SignificantPointMatcher, ShortestPairWinsAndEachPointIsUsedOnce) {
  // Previous A (0,0) and B (1,0); current c0 (0.1,0) and c1 (0.05,0) both want A.
  const auto previous = pointsAt({{0.0, 0.0}, {1.0, 0.0}});
  const auto current = pointsAt({{0.1, 0.0}, {0.05, 0.0}});
  SignificantPointMatcher matcher;
  const auto& wide = matcher.match(previous, Pose2(), current, 1.0, PointRoles::Any);
  ASSERT_EQ(wide.size(), 2u);
  EXPECT_EQ(wide[0].current, 1u);  // c1-A, 0.05 m
  EXPECT_EQ(wide[0].previous, 0u);
  EXPECT_NEAR(wide[0].distance, 0.05, 1e-6);
  EXPECT_EQ(wide[1].current, 0u);  // c0 falls back to its second nearest, B, 0.9 m
  EXPECT_EQ(wide[1].previous, 1u);
  EXPECT_NEAR(wide[1].distance, 0.9, 1e-6);

  const auto& gated = matcher.match(previous, Pose2(), current, 0.5, PointRoles::Any);
  ASSERT_EQ(gated.size(), 1u);  // c0-B is farther than the gate
  EXPECT_EQ(gated[0].current, 1u);
}

TEST(SignificantPointMatcher, OnlyTheTwoNearestAreCandidates) {
  // c0 and c1 take A and B; c2's two nearest are A and B, so it stays unmatched although C is
  // free and inside the gate.
  const auto previous = pointsAt({{0.0, 0.0}, {0.3, 0.0}, {-0.6, 0.0}});
  const auto current = pointsAt({{0.01, 0.0}, {0.29, 0.0}, {-0.05, 0.0}});
  SignificantPointMatcher matcher;
  const auto& pairs = matcher.match(previous, Pose2(), current, 1.0, PointRoles::Any);
  ASSERT_EQ(pairs.size(), 2u);
  for (const SignificantPointPair& pair : pairs) EXPECT_NE(pair.current, 2u);
}

TEST(SignificantPointMatcher, ALegStepPairsEachPointWithOneOfItsRole) {
  // A leg's first end, eccentric point and last end, 3 cm apart, step 2 cm along it: each current
  // point is nearer to the previous point ahead of it than to its own.
  const auto previous = pointsAt({{0.00, 3.0}, {0.03, 3.0}, {0.06, 3.0}});
  const auto current = pointsAt({{0.02, 3.0}, {0.05, 3.0}, {0.08, 3.0}});
  SignificantPointMatcher matcher;
  const auto& same = matcher.match(previous, Pose2(), current, 0.2, PointRoles::Same);
  ASSERT_EQ(same.size(), 3u);
  for (const SignificantPointPair& pair : same) {
    EXPECT_EQ(pair.previous, pair.current);
    EXPECT_NEAR(pair.distance, 0.02, 1e-6);
  }
  // Fig. 21 as printed pairs neighbours: the shorter pairs win and the step shrinks.
  const auto& any = matcher.match(previous, Pose2(), current, 0.2, PointRoles::Any);
  double mean_step = 0.0;
  for (const SignificantPointPair& pair : any)
    mean_step += (current[pair.current].position - matcher.movedPrevious()[pair.previous]).x() / any.size();
  EXPECT_LT(mean_step, 0.015);
}

TEST(SignificantPointMatcher, APointWhoseTwoNearestHaveOtherRolesStaysUnpaired) {
  // A last end whose two nearest previous points are interior points is not paired, although a
  // previous last end lies within the gate beyond them.
  const auto previous =
      makeFeatures({realObject({{0.0, 2.0}, {0.10, 2.0}, {0.11, 2.0}, {0.3, 2.0}})}).significant_points;
  const auto current = makeFeatures({realObject({{-0.5, 2.0}, {0.105, 2.0}})}).significant_points;
  SignificantPointMatcher matcher;
  const auto& pairs = matcher.match(previous, Pose2(), current, 0.5, PointRoles::Same);
  for (const SignificantPointPair& pair : pairs) EXPECT_NE(pair.current, 1u);
  const auto& any = matcher.match(previous, Pose2(), current, 0.5, PointRoles::Any);
  EXPECT_TRUE(std::any_of(any.begin(), any.end(), [](const SignificantPointPair& pair) { return pair.current == 1u; }));
}

TEST(SignificantPointMatcher, AgreesWithABruteForceReferenceOnRandomPoints) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  std::normal_distribution<double> jitter(0.0, 0.15);
  SignificantPointMatcher matcher;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> before, after;
    for (int i = 0; i < 60; ++i) {
      before.push_back({coordinate(generator), coordinate(generator)});
      if (i % 7 != 3) after.push_back(before.back() + Eigen::Vector2d(jitter(generator), jitter(generator)));
    }
    const auto previous = pointsAt(before);
    const auto current = pointsAt(after);
    const auto& pairs = matcher.match(previous, Pose2(), current, 0.4, PointRoles::Any);
    const auto expected = referenceMatch(matcher.movedPrevious(), current, 0.4);
    ASSERT_EQ(pairs.size(), expected.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      EXPECT_EQ(pairs[k].previous, expected[k].previous);
      EXPECT_EQ(pairs[k].current, expected[k].current);
      if (k > 0) {
        EXPECT_LE(pairs[k - 1].distance, pairs[k].distance);
      }
    }
  }
}

TEST(SignificantPointMatcher, APointRightAtTheGateIsPairedAndOneBeyondIsNot) {
  // The gate bounds the tree search itself; a pair at exactly the gate distance still counts.
  const auto previous = pointsAt({{0.0, 0.0}, {5.0, 0.0}});
  const auto at_gate = pointsAt({{0.25, 0.0}, {5.0, 0.5}});
  SignificantPointMatcher matcher;
  const auto& pairs = matcher.match(previous, Pose2(), at_gate, 0.25, PointRoles::Any);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].previous, 0u);
  EXPECT_EQ(pairs[0].current, 0u);
  EXPECT_FLOAT_EQ(pairs[0].distance, 0.25f);
  const auto beyond = pointsAt({{0.2501, 0.0}, {5.0, 0.5}});
  EXPECT_TRUE(matcher.match(previous, Pose2(), beyond, 0.25, PointRoles::Any).empty());
}

TEST(SignificantPointMatcher, EmptyScansGiveNoPairs) {
  const auto points = pointsAt({{1.0, 0.0}, {2.0, 0.0}});
  SignificantPointMatcher matcher;
  EXPECT_TRUE(matcher.match({}, Pose2(), points, 1.0, PointRoles::Any).empty());
  EXPECT_TRUE(matcher.match(points, Pose2(), {}, 1.0, PointRoles::Any).empty());
  EXPECT_EQ(matcher.match(points, Pose2(), points, 1.0, PointRoles::Any).size(), 2u);  // and recovers
}

}  // namespace
}  // namespace laser_moving_obstacles
