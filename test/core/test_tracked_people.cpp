#include <gtest/gtest.h>

#include <vector>

#include "laser_moving_obstacles/core/tracked_people.h"

namespace laser_moving_obstacles {
namespace {

constexpr double kMaxSpan = 0.8;  // m, GroupTrackerParams::max_span

TrackedObject leg(std::uint32_t id, const Eigen::Vector2d& position, ObstacleState state) {
  TrackedObject object;
  object.id = id;
  object.position = position;
  object.state = state;
  object.confidence = 0.5f;
  return object;
}

/// A walking person at 1 m/s along x whose parts have been the legs 1 and 2.
PersonTrack walkingPerson() {
  PersonTrack person;
  person.id = 10;
  person.motion.state = ObstacleState::Moving;
  person.motion.confidence = 0.9f;
  person.motion.velocity = Eigen::Vector2d(1.0, 0.0);
  person.observations = 12;
  person.first_seen = 1.0;
  person.part_ids = {1, 2};
  return person;
}

TEST(AssemblePeople, ALegHiddenBehindTheOtherIsPartOfThePersonSeen) {
  PersonTrack person = walkingPerson();
  person.parts = {0};
  const std::vector<TrackedObject> objects = {leg(1, {2.0, 0.0}, ObstacleState::Moving),
                                              leg(7, {5.0, 0.0}, ObstacleState::Static)};
  const std::vector<TrackedObject> hidden = {leg(2, {2.2, 0.0}, ObstacleState::Moving),
                                             leg(8, {6.0, 0.0}, ObstacleState::Moving)};
  std::vector<TrackedPerson> people;
  assemblePeople({person}, objects, hidden, kMaxSpan, people);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].track.id, 10u);
  EXPECT_EQ(people[0].track.state, ObstacleState::Moving);
  EXPECT_EQ(people[0].parts, (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(people[0].hidden_parts, (std::vector<std::uint32_t>{0}));
  EXPECT_NEAR(people[0].track.position.x(), 2.1, 1e-12) << "between the leg seen and the one hidden";
  EXPECT_DOUBLE_EQ(people[0].track.velocity.x(), 1.0);
  EXPECT_EQ(people[0].track.observations, 12u);
  // A hidden leg farther than a stride from the legs seen is not this person's any more: the
  // group went on with other objects.
  std::vector<TrackedObject> far_hidden = hidden;
  far_hidden[0].position = Eigen::Vector2d(3.0, 0.0);
  assemblePeople({person}, objects, far_hidden, kMaxSpan, people);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_TRUE(people[0].hidden_parts.empty());
}

TEST(AssemblePeople, APersonWhoseLegsAreAllHiddenIsMovingBetweenThem) {
  PersonTrack person = walkingPerson();  // lost by the GroupTracker: no group, no parts
  const std::vector<TrackedObject> hidden = {leg(1, {2.0, 0.0}, ObstacleState::Moving),
                                             leg(2, {2.4, 0.2}, ObstacleState::Moving)};
  std::vector<TrackedPerson> people;
  assemblePeople({person}, {}, hidden, kMaxSpan, people);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].track.state, ObstacleState::Moving);
  EXPECT_EQ(people[0].hidden_parts.size(), 2u);
  EXPECT_NEAR(people[0].track.position.x(), 2.2, 1e-12);
  EXPECT_NEAR(people[0].track.position.y(), 0.1, 1e-12);
  // With no part seen or hidden it is not reported.
  assemblePeople({person}, {}, {}, kMaxSpan, people);
  EXPECT_TRUE(people.empty());
}

TEST(AssemblePeople, AGroupWhoseRaisedPartsLieOnAStaticSurfaceIsStatic) {
  PersonTrack person = walkingPerson();
  person.parts = {0, 1};
  std::vector<TrackedObject> objects = {leg(1, {2.0, 0.0}, ObstacleState::Static),
                                        leg(2, {2.2, 0.0}, ObstacleState::Static)};
  objects[0].moving_with_group = true;  // raised by the group, lowered by the static-surface check
  std::vector<TrackedPerson> people;
  assemblePeople({person}, objects, {}, kMaxSpan, people);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].track.state, ObstacleState::Static);
  EXPECT_EQ(people[0].track.velocity.norm(), 0.0);
  // Parts too young to tell (a leg seen again): not yet known to move.
  objects[0].moving_with_group = false;
  assemblePeople({person}, objects, {}, kMaxSpan, people);
  EXPECT_EQ(people[0].track.state, ObstacleState::Unknown);
}

TEST(AssemblePeople, APartMovingByItsOwnTrackMovesAStillGroupAtItsVelocity) {
  PersonTrack person = walkingPerson();
  person.motion.state = ObstacleState::Static;
  person.motion.velocity.setZero();
  person.parts = {0, 1};
  std::vector<TrackedObject> objects = {leg(1, {2.0, 0.0}, ObstacleState::Static),
                                        leg(2, {2.2, 0.0}, ObstacleState::Moving)};
  objects[1].velocity = Eigen::Vector2d(0.0, 0.7);
  objects[1].confidence = 0.8f;
  std::vector<TrackedPerson> people;
  assemblePeople({person}, objects, {}, kMaxSpan, people);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].track.state, ObstacleState::Moving);
  EXPECT_DOUBLE_EQ(people[0].track.velocity.y(), 0.7);
  EXPECT_FLOAT_EQ(people[0].track.confidence, 0.8f);
}

TEST(AssemblePeople, AHiddenLegBelongsToOnePersonOnly) {
  PersonTrack first = walkingPerson(), second = walkingPerson();
  second.id = 11;
  const std::vector<TrackedObject> hidden = {leg(1, {2.0, 0.0}, ObstacleState::Moving)};
  std::vector<TrackedPerson> people;
  assemblePeople({first, second}, {}, hidden, kMaxSpan, people);
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0].track.id, 10u);
}

}  // namespace
}  // namespace laser_moving_obstacles
