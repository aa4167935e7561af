#include <gtest/gtest.h>

#include <vector>

#include "laser_moving_obstacles/core/hidden_obstacles.h"

namespace laser_moving_obstacles {
namespace {

constexpr double kScanPeriod = 0.025;  // s, 40 Hz
constexpr double kMemory = 0.2;        // s, as lost_track_memory
constexpr double kDistance = 0.2;      // m, as lost_track_distance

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
  const Eigen::Vector2d start(2.0, 1.0), velocity(1.0, -0.5);
  EXPECT_TRUE(hidden.update(0.0, {trackedObject(7, ObstacleState::Moving, start, velocity)}, kMemory, kDistance).empty());

  // Hidden for 8 scans (0.2 s): reported each scan, moved on at its velocity.
  for (int k = 1; k <= 8; ++k) {
    const double stamp = k * kScanPeriod;
    const std::vector<TrackedObject>& reported = hidden.update(stamp, {}, kMemory, kDistance);
    ASSERT_EQ(reported.size(), 1u) << "scan " << k;
    EXPECT_EQ(reported[0].id, 7u);
    EXPECT_EQ(reported[0].state, ObstacleState::Moving);
    EXPECT_NEAR((reported[0].position - (start + velocity * stamp)).norm(), 0.0, 1e-9) << "scan " << k;
    EXPECT_EQ(reported[0].velocity, velocity);
    EXPECT_EQ(reported[0].observations, 30u);
  }
  // Longer than the memory: forgotten.
  EXPECT_TRUE(hidden.update(9 * kScanPeriod, {}, kMemory, kDistance).empty());
  EXPECT_TRUE(hidden.update(10 * kScanPeriod, {}, kMemory, kDistance).empty());
}

TEST(HiddenObstacles, StaticAndUnknownObjectsThatVanishAreNotReported) {
  HiddenObstacles hidden;
  hidden.update(0.0,
                {trackedObject(1, ObstacleState::Static, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d::Zero()),
                 trackedObject(2, ObstacleState::Unknown, Eigen::Vector2d(3.0, 0.0), Eigen::Vector2d(0.5, 0.0))},
                kMemory, kDistance);
  EXPECT_TRUE(hidden.update(kScanPeriod, {}, kMemory, kDistance).empty());
}

TEST(HiddenObstacles, AnObjectSeenAgainIsNotHiddenAndItsMemoryRestartsFromThen) {
  HiddenObstacles hidden;
  const Eigen::Vector2d velocity(1.0, 0.0);
  hidden.update(0.0, {trackedObject(3, ObstacleState::Moving, Eigen::Vector2d(0.0, 0.0), velocity)}, kMemory, kDistance);
  ASSERT_EQ(hidden.update(kScanPeriod, {}, kMemory, kDistance).size(), 1u);
  // Seen again (STATIC now): not reported as hidden, and not remembered as MOVING.
  EXPECT_TRUE(hidden.update(2 * kScanPeriod,
                            {trackedObject(3, ObstacleState::Static, Eigen::Vector2d(0.05, 0.0), Eigen::Vector2d::Zero())},
                            kMemory, kDistance)
                  .empty());
  EXPECT_TRUE(hidden.update(3 * kScanPeriod, {}, kMemory, kDistance).empty());

  // MOVING when seen again at 0.15 s: hidden from then on, for the memory counted from then.
  const Eigen::Vector2d seen_at(0.15, 0.0);
  hidden.update(6 * kScanPeriod, {trackedObject(3, ObstacleState::Moving, seen_at, velocity)}, kMemory, kDistance);
  const std::vector<TrackedObject>& reported = hidden.update(6 * kScanPeriod + kMemory, {}, kMemory, kDistance);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_NEAR((reported[0].position - (seen_at + velocity * kMemory)).norm(), 0.0, 1e-9);
}

TEST(HiddenObstacles, OnlyTheMissingOfSeveralMovingObjectsIsHidden) {
  HiddenObstacles hidden;
  const Eigen::Vector2d velocity(0.0, 1.0);
  hidden.update(0.0,
                {trackedObject(4, ObstacleState::Moving, Eigen::Vector2d(1.0, 0.0), velocity),
                 trackedObject(5, ObstacleState::Moving, Eigen::Vector2d(1.5, 0.0), velocity)},
                kMemory, kDistance);
  const std::vector<TrackedObject>& reported = hidden.update(
      kScanPeriod, {trackedObject(5, ObstacleState::Moving, Eigen::Vector2d(1.5, 0.025), velocity)}, kMemory, kDistance);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].id, 4u);
}

TEST(HiddenObstacles, AMovingObjectWhereAHiddenOneIsExpectedReportsItAlone) {
  HiddenObstacles hidden;
  const Eigen::Vector2d velocity(1.0, 0.0);
  hidden.update(0.0, {trackedObject(9, ObstacleState::Moving, Eigen::Vector2d(2.0, 0.0), velocity)}, kMemory, kDistance);
  // The same leg under a new id, 0.15 m from where the hidden one is expected (2.025, 0): one
  // report is enough. Not MOVING yet, it does not stand for it.
  const Eigen::Vector2d beside(2.025, 0.15);
  EXPECT_TRUE(hidden.update(kScanPeriod, {trackedObject(10, ObstacleState::Moving, beside, velocity)}, kMemory, kDistance)
                  .empty());
  const std::vector<TrackedObject>& reported = hidden.update(
      2 * kScanPeriod, {trackedObject(10, ObstacleState::Unknown, beside, Eigen::Vector2d::Zero())}, kMemory, kDistance);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].id, 9u);
}

TEST(HiddenObstacles, ZeroMemoryOrAResetReportsNothing) {
  HiddenObstacles hidden;
  const TrackedObject walking = trackedObject(6, ObstacleState::Moving, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 0.0));
  hidden.update(0.0, {walking}, 0.0, kDistance);
  EXPECT_TRUE(hidden.update(kScanPeriod, {}, 0.0, kDistance).empty());

  hidden.update(1.0, {walking}, kMemory, kDistance);
  hidden.reset();
  EXPECT_TRUE(hidden.update(1.0 + kScanPeriod, {}, kMemory, kDistance).empty());
}

TEST(HiddenObstacles, TimeGoingBackwardsReportsNothing) {
  HiddenObstacles hidden;
  hidden.update(5.0, {trackedObject(8, ObstacleState::Moving, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 0.0))},
                kMemory, kDistance);
  EXPECT_TRUE(hidden.update(4.9, {}, kMemory, kDistance).empty());
}

}  // namespace
}  // namespace laser_moving_obstacles
