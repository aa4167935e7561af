#include <gtest/gtest.h>

#include <vector>

#include "laser_moving_obstacles/core/moving_confirmation.h"

namespace laser_moving_obstacles {
namespace {

constexpr double kConfirmationTime = 0.05;  // s, longer than the default to test scans closer
constexpr double kMemory = 1.2;             // s
constexpr double kInterval = 0.1;           // s, a 10 Hz scanner

TrackedObject object(std::uint32_t id, ObstacleState state) {
  TrackedObject tracked;
  tracked.id = id;
  tracked.state = state;
  tracked.reason = state == ObstacleState::Moving ? StateReason::Displacement : StateReason::TooYoung;
  tracked.velocity = Eigen::Vector2d(1.0, 0.0);
  return tracked;
}

/// The state `confirmation` reports for a lone object `id` whose evidence is `state` at `stamp`.
ObstacleState reported(MovingConfirmation& confirmation, double stamp, std::uint32_t id, ObstacleState state) {
  std::vector<TrackedPerson> people;
  std::vector<TrackedObject> objects = {object(id, state)}, hidden;
  confirmation.update(stamp, kConfirmationTime, kMemory, people, objects, hidden);
  return objects[0].state;
}

TEST(MovingConfirmation, OneScansMotionOfALoneObjectIsUnknownUntilTheNextScanConfirmsIt) {
  MovingConfirmation confirmation;
  std::vector<TrackedPerson> people;
  std::vector<TrackedObject> objects = {object(3, ObstacleState::Moving)}, hidden;
  confirmation.update(1.0, kConfirmationTime, kMemory, people, objects, hidden);
  EXPECT_EQ(objects[0].state, ObstacleState::Unknown);
  EXPECT_EQ(objects[0].reason, StateReason::TooYoung);
  EXPECT_EQ(objects[0].velocity.norm(), 0.0);
  EXPECT_EQ(reported(confirmation, 1.0 + kInterval, 3, ObstacleState::Moving), ObstacleState::Moving);
}

TEST(MovingConfirmation, MotionThatStopsBeforeItIsConfirmedStartsAfresh) {
  MovingConfirmation confirmation;
  EXPECT_EQ(reported(confirmation, 1.0, 3, ObstacleState::Moving), ObstacleState::Unknown);
  EXPECT_EQ(reported(confirmation, 1.1, 3, ObstacleState::Static), ObstacleState::Static);
  EXPECT_EQ(reported(confirmation, 1.2, 3, ObstacleState::Moving), ObstacleState::Unknown);
  EXPECT_EQ(reported(confirmation, 1.3, 3, ObstacleState::Moving), ObstacleState::Moving);
}

TEST(MovingConfirmation, ATrackConfirmedOnceIsMovingAtOnceAfterItHeldStill) {
  MovingConfirmation confirmation;
  reported(confirmation, 1.0, 3, ObstacleState::Moving);
  reported(confirmation, 1.1, 3, ObstacleState::Moving);
  EXPECT_EQ(reported(confirmation, 1.2, 3, ObstacleState::Static), ObstacleState::Static);
  EXPECT_EQ(reported(confirmation, 1.3, 3, ObstacleState::Moving), ObstacleState::Moving);
}

TEST(MovingConfirmation, ScansCloserThanTheConfirmationTimeDoNotConfirm) {
  MovingConfirmation confirmation;
  EXPECT_EQ(reported(confirmation, 1.0, 3, ObstacleState::Moving), ObstacleState::Unknown);
  EXPECT_EQ(reported(confirmation, 1.025, 3, ObstacleState::Moving), ObstacleState::Unknown);
  EXPECT_EQ(reported(confirmation, 1.05, 3, ObstacleState::Moving), ObstacleState::Moving);
}

TEST(MovingConfirmation, ZeroConfirmationTimeReportsAtOnce) {
  MovingConfirmation confirmation;
  std::vector<TrackedPerson> people;
  std::vector<TrackedObject> objects = {object(3, ObstacleState::Moving)}, hidden;
  confirmation.update(1.0, 0.0, kMemory, people, objects, hidden);
  EXPECT_EQ(objects[0].state, ObstacleState::Moving);
}

TEST(MovingConfirmation, APersonsPartIsMovingAtOnceAndConfirmedOnItsOwnLater) {
  MovingConfirmation confirmation;
  std::vector<TrackedPerson> people(1);
  people[0].parts = {0};
  std::vector<TrackedObject> objects = {object(3, ObstacleState::Moving), object(4, ObstacleState::Moving)}, hidden;
  confirmation.update(1.0, kConfirmationTime, kMemory, people, objects, hidden);
  EXPECT_EQ(objects[0].state, ObstacleState::Moving);
  EXPECT_EQ(objects[1].state, ObstacleState::Unknown);
  // The leg goes on alone: its track's motion has lasted long enough.
  EXPECT_EQ(reported(confirmation, 1.1, 3, ObstacleState::Moving), ObstacleState::Moving);
}

/// A MOVING person made of the object 3 (index 0 of the scan), whose parts within the last gait
/// cycle were `recent_parts` objects.
TrackedPerson personOfObjectZero(std::size_t recent_parts) {
  TrackedPerson person;
  person.track = object(20, ObstacleState::Moving);
  person.track.reason = StateReason::Parts;
  person.parts = {0};
  person.recent_parts = recent_parts;
  return person;
}

TEST(MovingConfirmation, APersonOfOneObjectIsUnknownWithItsPartUntilTheNextScan) {
  MovingConfirmation confirmation;
  for (const double stamp : {1.0, 1.1}) {
    std::vector<TrackedPerson> people = {personOfObjectZero(1)};
    std::vector<TrackedObject> objects = {object(3, ObstacleState::Moving)}, hidden;
    confirmation.update(stamp, kConfirmationTime, kMemory, people, objects, hidden);
    const ObstacleState expected = stamp < 1.05 ? ObstacleState::Unknown : ObstacleState::Moving;
    EXPECT_EQ(people[0].track.state, expected) << stamp;
    EXPECT_EQ(objects[0].state, expected) << stamp;
  }
}

TEST(MovingConfirmation, APersonOfTwoObjectsIsMovingAtOnce) {
  MovingConfirmation confirmation;
  std::vector<TrackedPerson> people = {personOfObjectZero(2)};
  std::vector<TrackedObject> objects = {object(3, ObstacleState::Moving)}, hidden;
  confirmation.update(1.0, kConfirmationTime, kMemory, people, objects, hidden);
  EXPECT_EQ(people[0].track.state, ObstacleState::Moving);
  EXPECT_EQ(objects[0].state, ObstacleState::Moving);
}

TEST(MovingConfirmation, APersonOfAnObjectWhoseTrackIsConfirmedIsMovingAtOnce) {
  MovingConfirmation confirmation;
  reported(confirmation, 1.0, 3, ObstacleState::Moving);
  reported(confirmation, 1.1, 3, ObstacleState::Moving);
  std::vector<TrackedPerson> people = {personOfObjectZero(1)};
  std::vector<TrackedObject> objects = {object(3, ObstacleState::Moving)}, hidden;
  confirmation.update(1.2, kConfirmationTime, kMemory, people, objects, hidden);
  EXPECT_EQ(people[0].track.state, ObstacleState::Moving);
}

TEST(MovingConfirmation, AnUnconfirmedHiddenObjectIsNotReportedAndThePeoplesHiddenPartsFollow) {
  MovingConfirmation confirmation;
  reported(confirmation, 1.0, 5, ObstacleState::Moving);
  reported(confirmation, 1.1, 5, ObstacleState::Moving);  // 5 confirmed
  reported(confirmation, 1.1, 6, ObstacleState::Moving);  // 6 not
  std::vector<TrackedPerson> people(1);
  people[0].hidden_parts = {2};
  std::vector<TrackedObject> objects;
  std::vector<TrackedObject> hidden = {object(6, ObstacleState::Moving), object(5, ObstacleState::Moving),
                                       object(7, ObstacleState::Moving)};
  hidden[0].reason = hidden[1].reason = hidden[2].reason = StateReason::Hidden;
  confirmation.update(1.2, kConfirmationTime, kMemory, people, objects, hidden);
  ASSERT_EQ(hidden.size(), 2u);
  EXPECT_EQ(hidden[0].id, 5u);
  EXPECT_EQ(hidden[1].id, 7u);  // a person's part, unconfirmed or not
  ASSERT_EQ(people[0].hidden_parts.size(), 1u);
  EXPECT_EQ(people[0].hidden_parts[0], 1u);
  // Hidden, 6 neither confirmed nor lost its streak: seen MOVING again, it is confirmed.
  EXPECT_EQ(reported(confirmation, 1.3, 6, ObstacleState::Moving), ObstacleState::Moving);
}

TEST(MovingConfirmation, ATrackUnseenLongerThanTheMemoryIsForgotten) {
  MovingConfirmation confirmation;
  reported(confirmation, 1.0, 3, ObstacleState::Moving);
  reported(confirmation, 1.1, 3, ObstacleState::Moving);
  reported(confirmation, 1.1 + 2.0 * kMemory, 4, ObstacleState::Static);
  EXPECT_EQ(reported(confirmation, 1.2 + 2.0 * kMemory, 3, ObstacleState::Moving), ObstacleState::Unknown);
}

}  // namespace
}  // namespace laser_moving_obstacles
