#include <gtest/gtest.h>

#include <vector>

#include "laser_moving_obstacles/core/hidden_obstacles.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_room.h"

namespace laser_moving_obstacles {
namespace {

constexpr double kScanPeriod = 0.025;  // s, 40 Hz
constexpr double kMemory = 0.2;        // s
const HiddenObstacleParams kParams{kMemory, 0.2, 0.5, 0.1};  // memory, reach, covered distance, free radius
const HiddenObstacleParams kNoMemory{0.0, 0.2, 0.5, 0.1};

TrackedObject trackedObject(std::uint32_t id, ObstacleState state, const Eigen::Vector2d& position,
                            const Eigen::Vector2d& velocity) {
  TrackedObject object;
  object.id = id;
  object.state = state;
  object.position = position;
  object.velocity = velocity;
  object.confidence = 0.9f;
  object.observations = 30;
  return object;
}

TEST(HiddenObstacles, AMovingObjectNoLongerSeenIsReportedWhereItIsExpectedForTheMemory) {
  HiddenObstacles hidden;
  const Eigen::Vector2d start(2.0, 1.0), velocity(0.8, -0.4);  // 0.18 m in 0.2 s: within reach
  EXPECT_TRUE(hidden.update(0.0, {trackedObject(7, ObstacleState::Moving, start, velocity)}, kParams).empty());

  // Hidden for 8 scans (0.2 s): reported each scan, moved on at its velocity.
  for (int k = 1; k <= 8; ++k) {
    const double stamp = k * kScanPeriod;
    const std::vector<TrackedObject>& reported = hidden.update(stamp, {}, kParams);
    ASSERT_EQ(reported.size(), 1u) << "scan " << k;
    EXPECT_EQ(reported[0].id, 7u);
    EXPECT_EQ(reported[0].state, ObstacleState::Moving);
    EXPECT_NEAR((reported[0].position - (start + velocity * stamp)).norm(), 0.0, 1e-9) << "scan " << k;
    EXPECT_EQ(reported[0].velocity, velocity);
    EXPECT_EQ(reported[0].observations, 30u);
  }
  // Longer than the memory: forgotten.
  EXPECT_TRUE(hidden.update(9 * kScanPeriod, {}, kParams).empty());
  EXPECT_TRUE(hidden.update(10 * kScanPeriod, {}, kParams).empty());
}

TEST(HiddenObstacles, StaticAndUnknownObjectsThatVanishAreNotReported) {
  HiddenObstacles hidden;
  hidden.update(0.0,
                {trackedObject(1, ObstacleState::Static, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()),
                 trackedObject(2, ObstacleState::Unknown, Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(0.5, 0.0))},
                kParams);
  EXPECT_TRUE(hidden.update(kScanPeriod, {}, kParams).empty());
}

TEST(HiddenObstacles, AnObjectMovingOnlyByEnteringSpaceSeenEmptyIsNotReportedHidden) {
  // Reported MOVING for one scan where the scans saw through, its track showed no motion: there
  // is nothing to predict it on. The same object MOVING by its displacements is reported hidden.
  for (const StateReason reason : {StateReason::FreeSpaceEntry, StateReason::Displacement}) {
    HiddenObstacles hidden;
    TrackedObject object = trackedObject(3, ObstacleState::Moving, Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d::Zero());
    object.reason = reason;
    hidden.update(0.0, {object}, kParams);
    const std::vector<TrackedObject>& reported = hidden.update(kScanPeriod, {}, kParams);
    EXPECT_EQ(reported.size(), reason == StateReason::FreeSpaceEntry ? 0u : 1u) << reasonName(reason);
    for (const TrackedObject& report : reported) EXPECT_EQ(report.reason, StateReason::Hidden);
  }
}

TEST(HiddenObstacles, AnObjectSeenAgainIsNotHiddenAndItsMemoryRestartsFromThen) {
  HiddenObstacles hidden;
  const Eigen::Vector2d velocity(1.0, 0.0);
  hidden.update(0.0, {trackedObject(3, ObstacleState::Moving, Eigen::Vector2d(0.0, 0.0), velocity)}, kParams);
  ASSERT_EQ(hidden.update(kScanPeriod, {}, kParams).size(), 1u);
  // Seen again (STATIC now): not reported as hidden, and not remembered as MOVING.
  EXPECT_TRUE(hidden.update(2 * kScanPeriod,
                            {trackedObject(3, ObstacleState::Static, Eigen::Vector2d(0.05, 0.0), Eigen::Vector2d::Zero())},
                            kParams)
                  .empty());
  EXPECT_TRUE(hidden.update(3 * kScanPeriod, {}, kParams).empty());

  // MOVING when seen again at 0.15 s: hidden from then on, for the memory counted from then.
  const Eigen::Vector2d seen_at(0.15, 0.0);
  hidden.update(6 * kScanPeriod, {trackedObject(3, ObstacleState::Moving, seen_at, velocity)}, kParams);
  const std::vector<TrackedObject>& reported = hidden.update(6 * kScanPeriod + kMemory, {}, kParams);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NEAR((reported[0].position - (seen_at + velocity * kMemory)).norm(), 0.0, 1e-9);
}

TEST(HiddenObstacles, OnlyTheMissingOfSeveralMovingObjectsIsHidden) {
  HiddenObstacles hidden;
  const Eigen::Vector2d velocity(0.0, 1.0);
  hidden.update(0.0,
                {trackedObject(4, ObstacleState::Moving, Eigen::Vector2d(1.0, 0.0), velocity),
                 trackedObject(5, ObstacleState::Moving, Eigen::Vector2d(2.0, 0.0), velocity)},
                kParams);
  const std::vector<TrackedObject>& reported = hidden.update(
      kScanPeriod, {trackedObject(5, ObstacleState::Moving, Eigen::Vector2d(2.0, 0.025), velocity)}, kParams);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].id, 4u);
}

TEST(HiddenObstacles, AMovingObjectWhereAHiddenOneIsExpectedReportsItAlone) {
  HiddenObstacles hidden;
  const Eigen::Vector2d velocity(1.0, 0.0);
  hidden.update(0.0, {trackedObject(9, ObstacleState::Moving, Eigen::Vector2d(2.0, 0.0), velocity)}, kParams);
  // The same leg under a new id, or the person's other leg, 0.4 m from where the hidden one is
  // expected (2.025, 0): one report is enough. Not MOVING (young, or a leg standing between two
  // steps), it does not stand for it.
  const Eigen::Vector2d beside(2.025, 0.4);
  EXPECT_TRUE(hidden.update(kScanPeriod, {trackedObject(10, ObstacleState::Moving, beside, velocity)}, kParams)
                  .empty());
  const std::vector<TrackedObject>& reported = hidden.update(
      2 * kScanPeriod, {trackedObject(10, ObstacleState::Unknown, beside, Eigen::Vector2d::Zero())}, kParams);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].id, 9u);
}

TEST(HiddenObstacles, ZeroMemoryOrAResetReportsNothing) {
  HiddenObstacles hidden;
  const TrackedObject walking = trackedObject(6, ObstacleState::Moving, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 0.0));
  hidden.update(0.0, {walking}, kNoMemory);
  EXPECT_TRUE(hidden.update(kScanPeriod, {}, kNoMemory).empty());

  hidden.update(1.0, {walking}, kParams);
  hidden.reset();
  EXPECT_TRUE(hidden.update(1.0 + kScanPeriod, {}, kParams).empty());
}

TEST(HiddenObstacles, TimeGoingBackwardsReportsNothing) {
  HiddenObstacles hidden;
  hidden.update(5.0, {trackedObject(8, ObstacleState::Moving, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 0.0))},
                kParams);
  EXPECT_TRUE(hidden.update(4.9, {}, kParams).empty());
}

TEST(HiddenObstacles, AFastObjectIsMovedOnNoFartherThanTheReach) {
  // A swinging leg's speed does not last: 2 m/s is followed for the reach (0.2 m), then held.
  HiddenObstacles hidden;
  const Eigen::Vector2d start(1.0, 0.0), velocity(2.0, 0.0);
  hidden.update(0.0, {trackedObject(11, ObstacleState::Moving, start, velocity)}, kParams);
  const std::vector<TrackedObject>& early = hidden.update(2 * kScanPeriod, {}, kParams);
  ASSERT_EQ(early.size(), 1u);
  EXPECT_NEAR((early[0].position - (start + velocity * 2 * kScanPeriod)).norm(), 0.0, 1e-9);
  const std::vector<TrackedObject>& late = hidden.update(6 * kScanPeriod, {}, kParams);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_NEAR((late[0].position - Eigen::Vector2d(1.2, 0.0)).norm(), 0.0, 1e-9);
}

// What a scan from the origin sees of `world`.
struct SeenScan {
  std::vector<float> ranges;
  ScanFeatures features;
};
SeenScan seen(const std::vector<testing_support::Shape>& world) {
  const testing_support::SyntheticScanner scanner;
  SeenScan scan;
  scan.ranges = scanner.scan(world);
  ScanPerception perception;
  scan.features = perception.process(ScanView(scan.ranges, scanner.geometry));
  return scan;
}

TEST(HiddenObstacles, AnObjectWhosePlaceTheScanSeesEmptyIsForgotten) {
  using testing_support::Shape;
  const Eigen::Vector2d velocity(0.0, 1.0);
  const Shape wall = Shape::segment(Eigen::Vector2d(4.0, -3.0), Eigen::Vector2d(4.0, 3.0));
  using Counts = std::pair<std::size_t, std::size_t>;
  const auto hidden_after_one_scan = [&](const Eigen::Vector2d& last_seen, const std::vector<Shape>& world) {
    HiddenObstacles hidden;
    hidden.update(0.0, {trackedObject(12, ObstacleState::Moving, last_seen, velocity)}, kParams);
    const SeenScan scan = seen(world);
    const ScanVisibility visibility(scan.features, Pose2());
    const std::size_t now = hidden.update(kScanPeriod, {}, kParams, &visibility).size();
    // Forgotten for good, or still remembered a scan later, when nothing is known of its place.
    return Counts(now, hidden.update(2 * kScanPeriod, {}, kParams).size());
  };
  // The beams pass its place and reach the wall behind: it is not there.
  EXPECT_EQ(hidden_after_one_scan(Eigen::Vector2d(2.0, 0.0), {wall}), Counts(0, 0));
  // Nothing behind it either: the beams return nothing up to range_max, the place was seen empty.
  EXPECT_EQ(hidden_after_one_scan(Eigen::Vector2d(2.0, 0.0), {}), Counts(0, 0));
  // A pillar in front of its place hides it: still reported.
  EXPECT_EQ(hidden_after_one_scan(Eigen::Vector2d(2.0, 0.0), {wall, Shape::circle(Eigen::Vector2d(1.0, 0.0), 0.2)}),
            Counts(1, 1));
  // Behind the scanner, out of its field of view: still reported.
  EXPECT_EQ(hidden_after_one_scan(Eigen::Vector2d(-2.0, 0.0), {wall}), Counts(1, 1));
}

}  // namespace
}  // namespace laser_moving_obstacles
