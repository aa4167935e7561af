#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "feature_builder.h"
#include "laser_moving_obstacles/core/group_tracker.h"
#include "laser_moving_obstacles/core/tracked_people.h"

namespace laser_moving_obstacles {
namespace {

using testing_support::makeFeatures;
using testing_support::realObject;
using testing_support::WorldObject;

constexpr double kScanPeriod = 0.025;  // s, 40 Hz

/// A small object (0.1 m across, as a leg) centred at `centre`, fixed frame = sensor frame.
WorldObject leg(const Eigen::Vector2d& centre) {
  return realObject({centre + Eigen::Vector2d(0.0, -0.05), centre + Eigen::Vector2d(0.0, 0.05)});
}

/// What the ObjectTracker says of one object this scan.
struct ObjectSays {
  std::uint32_t id;
  Eigen::Vector2d position;
  Eigen::Vector2d step;      ///< m, displacement since the previous scan
  ObstacleState state;       ///< by its own displacements
  double gait_speed;         ///< m/s over the gait cycle
  double gait_duration = 1.2;
  std::vector<Eigen::Vector2d> outline;  ///< empty: a leg at `position`
  bool real = true;                      ///< its displacement came from points that support motion
  bool centroid_corroborated = false;    ///< its own centroid corroborated its displacements
  bool measured = true;                  ///< its displacement was measured this scan
};

class GroupTrackerTest : public ::testing::Test {
 protected:
  /// One scan at `stamp`; returns the objects as the GroupTracker leaves them.
  std::vector<TrackedObject> scan(double stamp, const std::vector<ObjectSays>& says) {
    std::vector<WorldObject> world;
    std::vector<TrackedObject> objects;
    for (std::size_t k = 0; k < says.size(); ++k) {
      world.push_back(says[k].outline.empty() ? leg(says[k].position) : realObject(says[k].outline));
      TrackedObject object;
      object.id = says[k].id;
      object.object = static_cast<std::uint32_t>(k);
      object.position = says[k].position;
      object.state = says[k].state;
      object.first_seen = 0.0;
      object.gait_speed = says[k].gait_speed;
      object.gait_duration = says[k].gait_duration;
      object.latest_sample.stamp = says[k].measured ? stamp : stamp - kScanPeriod;
      object.latest_sample.duration = kScanPeriod;
      object.latest_sample.displacement = says[k].step;
      object.latest_sample.real = says[k].real;
      object.centroid_corroborated = says[k].centroid_corroborated;
      objects.push_back(object);
    }
    features_ = makeFeatures(world);
    groups_.update(stamp, features_, rules_, objects, ids_);
    return objects;
  }

  MotionClassificationParams rules_;
  GroupTracker groups_;
  TrackIds ids_;
  ScanFeatures features_;
};

// A person walks along x at 1 m/s: legs 0.2 m apart across, one swinging at 2 m/s from 0.3 m
// behind the other to 0.3 m ahead while the other stands, swapping every 0.3 s.
struct Walker {
  double speed = 1.0;
  Eigen::Vector2d left{-0.3, 0.1}, right{0.0, -0.1};
  bool left_swings = true;
  double swing_time = 0.0;

  void advance(double dt) {
    Eigen::Vector2d& swinging = left_swings ? left : right;
    swinging.x() += 2.0 * speed * dt;
    swing_time += dt;
    if (swing_time >= 0.3 - 1e-9) {
      swing_time = 0.0;
      left_swings = !left_swings;
    }
  }

  /// Advances one scan and says what the ObjectTracker would of the legs (ids 1 and 2), each at
  /// 1 m/s over a track of `gait_duration`: the swinging one MOVING by its own track when
  /// `swing_is_moving`, every other STATIC.
  std::vector<ObjectSays> step(bool swing_is_moving, double gait_duration = 1.2) {
    const Eigen::Vector2d left_before = left, right_before = right;
    advance(kScanPeriod);
    const ObstacleState swinging = swing_is_moving ? ObstacleState::Moving : ObstacleState::Static;
    return {{1, left, left - left_before, left_swings ? swinging : ObstacleState::Static, 1.0, gait_duration},
            {2, right, right - right_before, left_swings ? ObstacleState::Static : swinging, 1.0, gait_duration}};
  }

  /// Advances one scan and says the left leg (id 1) is MOVING by its own points and the right one
  /// (id 2) STATIC, whichever swings.
  std::vector<ObjectSays> stepLeftMoving() {
    const Eigen::Vector2d left_before = left, right_before = right;
    advance(kScanPeriod);
    return {{1, left, left - left_before, ObstacleState::Moving, 1.0},
            {2, right, right - right_before, ObstacleState::Static, 1.0}};
  }
};

TEST_F(GroupTrackerTest, StandingLegOfAWalkingPersonIsMovingWithItsGroup) {
  Walker walker;
  std::vector<TrackedObject> objects;
  // By their own tracks the swinging leg is MOVING and the standing one STATIC, but both moved
  // over the last gait cycle.
  for (int k = 0; k < 60; ++k) objects = scan((k + 1) * kScanPeriod, walker.step(true));
  ASSERT_EQ(groups_.groups().size(), 1u);
  const ObjectGroup& person = groups_.groups()[0];
  EXPECT_EQ(person.motion.state, ObstacleState::Moving);
  EXPECT_NEAR(person.motion.velocity.x(), 1.0, 0.05);
  EXPECT_NEAR(person.motion.velocity.y(), 0.0, 0.05);
  for (const TrackedObject& object : objects) EXPECT_EQ(object.state, ObstacleState::Moving) << "leg " << object.id;
  // The swinging leg is MOVING by itself, the standing one with the group, at the person's speed.
  const TrackedObject& standing = walker.left_swings ? objects[1] : objects[0];
  const TrackedObject& swinging = walker.left_swings ? objects[0] : objects[1];
  EXPECT_FALSE(swinging.moving_with_group);
  EXPECT_TRUE(standing.moving_with_group);
  EXPECT_NEAR(standing.velocity.x(), 1.0, 0.05);
}

TEST_F(GroupTrackerTest, AScanWithoutTheSwingingLegsDisplacementTellsNothingOfThePersonsSpeed) {
  // In every third scan the swinging leg's displacement is missing (its track split, or it was
  // seen again under a new id): the standing leg's alone would say the person stood then, and the
  // person would walk at two thirds of its speed.
  Walker walker;
  for (int k = 0; k < 60; ++k) {
    std::vector<ObjectSays> says = walker.step(true);
    if (k % 3 == 2) says[walker.left_swings ? 0 : 1].measured = false;
    scan((k + 1) * kScanPeriod, says);
  }
  ASSERT_EQ(groups_.groups().size(), 1u);
  EXPECT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
  EXPECT_NEAR(groups_.groups()[0].motion.velocity.x(), 1.0, 0.05);
}

TEST_F(GroupTrackerTest, AnObjectThatStoodStillOverTheGaitCycleIsNotCarriedAlong) {
  Walker walker;
  const Eigen::Vector2d chair_leg(0.2, -0.4);
  std::vector<TrackedObject> objects;
  for (int k = 0; k < 11; ++k) {
    const Eigen::Vector2d left = walker.left, right = walker.right;
    walker.advance(kScanPeriod);
    objects = scan((k + 1) * kScanPeriod,
                   {{1, walker.left, walker.left - left, ObstacleState::Moving, 1.0},
                    {2, walker.right, walker.right - right, ObstacleState::Static, 1.0},
                    {3, chair_leg, Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0}});
  }
  ASSERT_EQ(groups_.groups().size(), 1u);
  EXPECT_EQ(groups_.groups()[0].members.size(), 3u);
  EXPECT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
  EXPECT_EQ(objects[1].state, ObstacleState::Moving);
  EXPECT_EQ(objects[2].state, ObstacleState::Static);
  EXPECT_FALSE(objects[2].moving_with_group);
  // The person is the two legs: the chair leg is an object of its own.
  ASSERT_EQ(groups_.people().size(), 1u);
  EXPECT_EQ(groups_.people()[0].parts, (std::vector<std::uint32_t>{0, 1}));
}

TEST_F(GroupTrackerTest, AGroupWithoutAMovingMemberNeverMoves) {
  // Both objects' displacements say 1 m/s, but neither is MOVING by its own track and neither
  // has travelled faster than moving_speed over its own track (its centroid stayed while its
  // points slid): grouping adds no motion.
  std::vector<TrackedObject> objects;
  for (int k = 0; k < 40; ++k) {
    const double x = (k + 1) * kScanPeriod * 1.0;
    objects = scan((k + 1) * kScanPeriod,
                   {{1, Eigen::Vector2d(x, 0.1), Eigen::Vector2d(0.025, 0.0), ObstacleState::Static, 0.25},
                    {2, Eigen::Vector2d(x, -0.1), Eigen::Vector2d(0.025, 0.0), ObstacleState::Static, 0.25}});
    ASSERT_EQ(groups_.groups().size(), 1u);
    EXPECT_NE(groups_.groups()[0].motion.state, ObstacleState::Moving) << "scan " << k;
  }
  for (const TrackedObject& object : objects) EXPECT_EQ(object.state, ObstacleState::Static);
}

TEST_F(GroupTrackerTest, AGroupMovesByItsOwnDisplacementsWhenAMemberTravelledFastLongEnough) {
  // Neither leg passes the MOVING test over its own window (a leg's swing and stance scatter its
  // displacements), but each has travelled at 1 m/s over its track, and the midpoint of the two
  // moves steadily: the group is MOVING, and so are its legs. A member tracked for less than
  // min_observation_time (a leg just seen again) does not count yet; one tracked that long does,
  // though shorter than a window (legs hide each other, and their tracks restart).
  for (const double track_duration : {1.2, 0.3, 0.1}) {
    groups_.reset();
    Walker walker;
    std::vector<TrackedObject> objects;
    for (int k = 0; k < 40; ++k) objects = scan((k + 1) * kScanPeriod, walker.step(false, track_duration));
    ASSERT_EQ(groups_.groups().size(), 1u);
    const bool long_enough = track_duration >= rules_.min_observation_time;
    EXPECT_EQ(groups_.groups()[0].motion.state == ObstacleState::Moving, long_enough) << track_duration;
    for (const TrackedObject& object : objects)
      EXPECT_EQ(object.state == ObstacleState::Moving, long_enough) << "leg " << object.id << ", " << track_duration;
  }
}

TEST_F(GroupTrackerTest, ARestartedLegTrackVouchesForItsGroupAfterHalfTheMinimumObservationTime) {
  // A far leg's track restarts every 0.1-0.25 s as the legs hide each other. One leg's track is
  // long but has moved slowly over its gait cycle (0.25 m/s: enough to keep its group MOVING, not
  // to vouch for it becoming so); the other's restarted `fast_duration` s ago and has travelled at
  // 1 m/s since. The group is MOVING once that track covers half of min_observation_time.
  for (const double fast_duration : {0.1, 0.05}) {
    groups_.reset();
    Walker walker;
    for (int k = 0; k < 40; ++k) {
      std::vector<ObjectSays> says = walker.step(false);
      says[0].gait_speed = 0.25;
      says[1].gait_duration = fast_duration;
      scan((k + 1) * kScanPeriod, says);
    }
    ASSERT_EQ(groups_.groups().size(), 1u);
    const bool long_enough = fast_duration >= 0.5 * rules_.min_observation_time;
    EXPECT_EQ(groups_.groups()[0].motion.state == ObstacleState::Moving, long_enough) << fast_duration;
  }
}

TEST_F(GroupTrackerTest, ApparentDisplacementsMoveAGroupOfLegsButNotAGroupOfOne) {
  // Seen from a driving robot, the legs' ends are hidden by each other and by furniture: none of
  // their displacements is real. Each leg has travelled at 1 m/s by its own track. The person,
  // two legs, is MOVING; one such object alone is not (what moves may be the shadows on it).
  for (const bool both_legs : {true, false}) {
    groups_.reset();
    Walker walker;
    for (int k = 0; k < 40; ++k) {
      std::vector<ObjectSays> says = walker.step(false);
      for (ObjectSays& object : says) object.real = false;
      if (!both_legs) says.resize(1);
      scan((k + 1) * kScanPeriod, says);
    }
    ASSERT_EQ(groups_.groups().size(), 1u);
    EXPECT_EQ(groups_.groups()[0].motion.state == ObstacleState::Moving, both_legs) << both_legs;
  }
}

TEST_F(GroupTrackerTest, ALegAloneAfterBothWereSeenIsStillAPerson) {
  // As above, but both legs are seen for the first 0.1 s only, then the right one is hidden behind
  // the left: the group that held them both within the gait cycle needs no real displacements.
  Walker walker;
  for (int k = 0; k < 40; ++k) {
    std::vector<ObjectSays> says = walker.step(false);
    for (ObjectSays& object : says) object.real = false;
    if (k >= 4) says.resize(1);
    scan((k + 1) * kScanPeriod, says);
    ASSERT_EQ(groups_.groups().size(), 1u);
    if (k == 4) EXPECT_NE(groups_.groups()[0].motion.state, ObstacleState::Moving);
  }
  EXPECT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
}

TEST_F(GroupTrackerTest, AMembersCorroboratingCentroidLowersTheSignificanceTheGroupNeeds) {
  // Two legs walk side by side at 1 m/s, each having travelled that fast over its own track. Seen
  // by few beams, their displacements scatter by centimetres, so the group's speed is 2-3 standard
  // deviations above zero, short of the 3 needed. The legs' midpoint moves steadily, but it
  // corroborates the group's displacements only where a member's own centroid corroborates its.
  constexpr double kScatter = 0.06;  // m per scan, along the walk
  const double signs[] = {1, -1, -1, 1, 1, -1, 1, 1, -1, -1, 1, -1, -1, 1, -1, 1, 1, -1, 1, -1};
  for (const bool corroborated : {false, true}) {
    groups_.reset();
    int moving_from = -1;
    for (int k = 0; k < 20; ++k) {
      const double stamp = (k + 1) * kScanPeriod;
      const Eigen::Vector2d step(kScanPeriod + kScatter * signs[k], 0.0);
      std::vector<ObjectSays> says = {{1, Eigen::Vector2d(stamp, 0.1), step, ObstacleState::Static, 1.0},
                                      {2, Eigen::Vector2d(stamp, -0.1), step, ObstacleState::Static, 1.0}};
      says[0].centroid_corroborated = corroborated;
      scan(stamp, says);
      ASSERT_EQ(groups_.groups().size(), 1u);
      if (moving_from < 0 && groups_.groups()[0].motion.state == ObstacleState::Moving) moving_from = k;
    }
    const MotionEstimate& motion = groups_.groups()[0].motion;
    const double significance = motion.velocity.x() / std::sqrt(motion.velocity_covariance(0, 0));
    EXPECT_GT(significance, rules_.corroborated_speed_significance) << corroborated;
    EXPECT_LT(significance, rules_.min_speed_significance) << corroborated;
    // Corroborated, it is MOVING once the window's displacements pass 2 standard deviations.
    EXPECT_EQ(moving_from >= 0, corroborated) << moving_from;
    EXPECT_EQ(motion.state == ObstacleState::Moving, corroborated);
  }
}

TEST_F(GroupTrackerTest, TheGroupKeepsItsIdWhenLegTracksRestart) {
  Walker walker;
  std::uint32_t next_leg_id = 1;
  std::uint32_t left_id = next_leg_id++, right_id = next_leg_id++;
  std::uint32_t group_id = 0;
  for (int k = 0; k < 80; ++k) {
    const Eigen::Vector2d left = walker.left, right = walker.right;
    walker.advance(kScanPeriod);
    // A leg hidden behind the other comes back with a new track every 0.25 s.
    if (k % 10 == 9) left_id = next_leg_id++;
    const std::vector<TrackedObject> objects =
        scan((k + 1) * kScanPeriod, {{left_id, walker.left, walker.left - left, ObstacleState::Moving, 1.0},
                                     {right_id, walker.right, walker.right - right, ObstacleState::Static, 1.0}});
    ASSERT_EQ(groups_.groups().size(), 1u);
    if (k == 0) group_id = groups_.groups()[0].id;
    EXPECT_EQ(groups_.groups()[0].id, group_id) << "scan " << k;
  }
  EXPECT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
}

TEST_F(GroupTrackerTest, AWalkingPersonIsOnePersonWithBothLegsAsPartsAndOneIdWhileLegTracksRestart) {
  Walker walker;
  std::uint32_t next_leg_id = 1;
  std::uint32_t left_id = next_leg_id++, right_id = next_leg_id++;
  std::uint32_t person_id = 0;
  std::vector<TrackedObject> objects;
  for (int k = 0; k < 80; ++k) {
    const Eigen::Vector2d left = walker.left, right = walker.right;
    walker.advance(kScanPeriod);
    if (k % 10 == 9) left_id = next_leg_id++;  // the left leg hid behind the right one
    objects = scan((k + 1) * kScanPeriod, {{left_id, walker.left, walker.left - left, ObstacleState::Moving, 1.0},
                                           {right_id, walker.right, walker.right - right, ObstacleState::Static, 1.0}});
    if (groups_.people().empty()) continue;
    ASSERT_EQ(groups_.people().size(), 1u) << "scan " << k;
    const PersonTrack& person = groups_.people()[0];
    if (person_id == 0) person_id = person.id;
    EXPECT_EQ(person.id, person_id) << "scan " << k;
    EXPECT_EQ(person.parts.size(), 2u) << "in this scan, with both legs";
  }
  ASSERT_NE(person_id, 0u);
  const PersonTrack& person = groups_.people()[0];
  EXPECT_EQ(person.parts, (std::vector<std::uint32_t>{0, 1}));
  std::vector<TrackedPerson> reports;
  assemblePeople(groups_.people(), objects, {}, GroupTrackerParams().max_span, reports);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_TRUE((reports[0].track.position - 0.5 * (walker.left + walker.right)).norm() < 1e-9);
  EXPECT_TRUE(std::binary_search(person.part_ids.begin(), person.part_ids.end(), left_id));
  EXPECT_TRUE(std::binary_search(person.part_ids.begin(), person.part_ids.end(), right_id));
}

TEST_F(GroupTrackerTest, APersonWhoStopsStaysOnePersonWithItsLegs) {
  Walker walker;
  for (int k = 0; k < 60; ++k) scan((k + 1) * kScanPeriod, walker.step(true));
  ASSERT_EQ(groups_.people().size(), 1u);
  const std::uint32_t person_id = groups_.people()[0].id;
  // Standing for two gait cycles: the legs stand still by their own tracks.
  for (int k = 60; k < 60 + static_cast<int>(2.0 * rules_.gait_cycle_duration / kScanPeriod); ++k) {
    scan((k + 1) * kScanPeriod, {{1, walker.left, Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0},
                                 {2, walker.right, Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0}});
  }
  ASSERT_EQ(groups_.people().size(), 1u);
  EXPECT_EQ(groups_.people()[0].id, person_id);
  EXPECT_EQ(groups_.people()[0].parts.size(), 2u);
  EXPECT_NE(groups_.people()[0].motion.state, ObstacleState::Moving);
}

/// The published state of the one person of the last scan.
ObstacleState personState(const GroupTracker& groups, const std::vector<TrackedObject>& objects) {
  std::vector<TrackedPerson> reports;
  assemblePeople(groups.people(), objects, {}, GroupTrackerParams().max_span, reports);
  return reports.size() == 1 ? reports[0].track.state : ObstacleState::Unknown;
}

TEST_F(GroupTrackerTest, APersonWhoStopsIsNotMovingAFifthOfASecondLater) {
  // Its legs' own windows still hold the last steps for 0.4 s (MOVING by their own tracks), but
  // the midpoint of both legs has stood still: the person stopped.
  Walker walker;
  for (int k = 0; k < 60; ++k) scan((k + 1) * kScanPeriod, walker.step(true));
  ASSERT_EQ(groups_.people().size(), 1u);
  ASSERT_EQ(groups_.people()[0].motion.state, ObstacleState::Moving);
  const double stopped = 60 * kScanPeriod;
  std::vector<ObstacleState> states;
  for (int k = 60; k < 60 + static_cast<int>(0.4 / kScanPeriod); ++k) {
    const std::vector<TrackedObject> objects =
        scan((k + 1) * kScanPeriod, {{1, walker.left, Eigen::Vector2d::Zero(), ObstacleState::Moving, 1.0},
                                     {2, walker.right, Eigen::Vector2d::Zero(), ObstacleState::Moving, 1.0}});
    if ((k + 1) * kScanPeriod - stopped > 0.3) states.push_back(personState(groups_, objects));
  }
  ASSERT_FALSE(states.empty());
  for (const ObstacleState state : states) EXPECT_NE(state, ObstacleState::Moving);
}

TEST_F(GroupTrackerTest, AWalkerSeenByTheStanceLegAloneIsNotStopped) {
  // The swinging leg hides behind the other for 0.25 s: the group's midpoint is the stance leg,
  // which stands, while the person walks on.
  Walker walker;
  for (int k = 0; k < 60; ++k) scan((k + 1) * kScanPeriod, walker.step(true));
  ASSERT_EQ(groups_.people().size(), 1u);
  for (int k = 60; k < 60 + static_cast<int>(0.25 / kScanPeriod); ++k) {
    const std::vector<ObjectSays> legs = walker.step(true);
    const ObjectSays& stance = walker.left_swings ? legs[1] : legs[0];
    const std::vector<TrackedObject> objects = scan((k + 1) * kScanPeriod, {stance});
    EXPECT_EQ(personState(groups_, objects), ObstacleState::Moving) << "scan " << k;
  }
}

TEST_F(GroupTrackerTest, TwoPeoplePassingEachOtherStayTwoPeople) {
  // Two walkers pass each other 0.8 m apart across, walking in opposite directions, each with
  // legs 0.2 m apart.
  Walker east, west;
  west.left = Eigen::Vector2d(1.8, 0.9);  // behind, for a walker heading west
  west.right = Eigen::Vector2d(1.5, 0.7);
  for (int k = 0; k < 120; ++k) {
    std::vector<ObjectSays> says = east.step(true);
    const Eigen::Vector2d left = west.left, right = west.right;
    west.advance(kScanPeriod);
    // The simulated walk goes along +x; mirror the second walker's progress onto -x.
    const Eigen::Vector2d left_step = west.left - left, right_step = west.right - right;
    west.left -= 2.0 * left_step;
    west.right -= 2.0 * right_step;
    says.push_back({3, west.left, -left_step, west.left_swings ? ObstacleState::Moving : ObstacleState::Static, 1.0});
    says.push_back({4, west.right, -right_step, west.left_swings ? ObstacleState::Static : ObstacleState::Moving, 1.0});
    scan((k + 1) * kScanPeriod, says);
    EXPECT_LE(groups_.people().size(), 2u) << "scan " << k;

    for (const PersonTrack& person : groups_.people()) EXPECT_LE(person.parts.size(), 2u) << "scan " << k;
  }
  ASSERT_EQ(groups_.people().size(), 2u);
  EXPECT_NE(groups_.people()[0].id, groups_.people()[1].id);
  // Each at its own walker's velocity: 1 m/s east, 1 m/s west.
  std::vector<double> speeds = {groups_.people()[0].motion.velocity.x(), groups_.people()[1].motion.velocity.x()};
  std::sort(speeds.begin(), speeds.end());
  EXPECT_NEAR(speeds[0], -1.0, 0.1);
  EXPECT_NEAR(speeds[1], 1.0, 0.1);
}

TEST_F(GroupTrackerTest, AGroupLostForAMomentContinuesWhereItWasHeading) {
  // The person walks at 1 m/s; for 0.2 s nothing of them is seen, then they are seen again
  // 0.2 m further on, as two new leg tracks.
  const GroupTrackerParams params;
  ASSERT_GT(params.memory, 0.2);
  Walker walker;
  std::uint32_t group_id = 0;
  std::vector<TrackedObject> objects;
  int k = 0;
  for (; k < 40; ++k) scan((k + 1) * kScanPeriod, walker.stepLeftMoving());
  ASSERT_EQ(groups_.groups().size(), 1u);
  group_id = groups_.groups()[0].id;
  for (; k < 48; ++k) {
    walker.advance(kScanPeriod);
    scan((k + 1) * kScanPeriod, {});
  }
  EXPECT_TRUE(groups_.groups().empty());
  // Seen again: two tracks with one displacement each, neither MOVING by itself yet.
  for (int again = 0; again < 2; ++again, ++k) {
    const Eigen::Vector2d left = walker.left, right = walker.right;
    walker.advance(kScanPeriod);
    objects = scan((k + 1) * kScanPeriod,
                   {{3, walker.left, walker.left - left, ObstacleState::Unknown, again ? 1.0 : 0.0, again ? 0.025 : 0.0},
                    {4, walker.right, walker.right - right, ObstacleState::Unknown, again ? 1.0 : 0.0, again ? 0.025 : 0.0}});
    ASSERT_EQ(groups_.groups().size(), 1u);
    EXPECT_EQ(groups_.groups()[0].id, group_id);
    EXPECT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
  }
  // First seen in the scan before, each has moved since: MOVING with the person.
  for (const TrackedObject& object : objects) EXPECT_EQ(object.state, ObstacleState::Moving);
  // But no member moves by itself any more: after the memory the group is no longer MOVING.
  for (int still = 0; still < 20; ++still, ++k) {
    const Eigen::Vector2d left = walker.left, right = walker.right;
    walker.advance(kScanPeriod);
    scan((k + 1) * kScanPeriod, {{3, walker.left, walker.left - left, ObstacleState::Unknown, 1.0, 0.05},
                                 {4, walker.right, walker.right - right, ObstacleState::Unknown, 1.0, 0.05}});
  }
  EXPECT_NE(groups_.groups()[0].motion.state, ObstacleState::Moving);
}

TEST_F(GroupTrackerTest, AWalkingPersonsGroupDoesNotContinueIntoStillObjectsItDidNotHold) {
  // The person walks beside a wall seen in pieces. For one scan neither leg is seen, but a piece
  // of the wall, still for a long while, is, within the association distance of where the person
  // is expected.
  const GroupTrackerParams params;
  Walker walker;
  int k = 0;
  for (; k < 40; ++k) scan((k + 1) * kScanPeriod, walker.stepLeftMoving());
  ASSERT_EQ(groups_.groups().size(), 1u);
  const std::uint32_t person = groups_.groups()[0].id;
  ASSERT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
  const Eigen::Vector2d expected = 0.5 * (walker.left + walker.right) + Eigen::Vector2d(kScanPeriod, 0.0);
  const Eigen::Vector2d wall_piece = expected + Eigen::Vector2d(-0.3, 0.45);
  ASSERT_LT((wall_piece - expected).norm(), params.association_distance);
  walker.advance(kScanPeriod);
  ++k;
  scan(k * kScanPeriod, {{9, wall_piece, Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0}});
  ASSERT_EQ(groups_.groups().size(), 1u);
  EXPECT_NE(groups_.groups()[0].id, person);
  EXPECT_NE(groups_.groups()[0].motion.state, ObstacleState::Moving);
  // The legs seen again, as new tracks, continue the person.
  const Eigen::Vector2d left = walker.left, right = walker.right;
  walker.advance(kScanPeriod);
  ++k;
  scan(k * kScanPeriod, {{3, walker.left, walker.left - left, ObstacleState::Unknown, 1.0, 0.025},
                         {4, walker.right, walker.right - right, ObstacleState::Unknown, 1.0, 0.025}});
  ASSERT_EQ(groups_.groups().size(), 1u);
  EXPECT_EQ(groups_.groups()[0].id, person);
  EXPECT_EQ(groups_.groups()[0].motion.state, ObstacleState::Moving);
  // A person who stops keeps their group: its legs, still now, were its members.
  for (int stopped = 0; stopped < 8; ++stopped) {
    ++k;
    scan(k * kScanPeriod, {{3, walker.left, Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0, 0.7},
                           {4, walker.right, Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0, 0.7}});
    ASSERT_EQ(groups_.groups().size(), 1u);
    EXPECT_EQ(groups_.groups()[0].id, person) << "scan " << stopped;
  }
}

TEST_F(GroupTrackerTest, LargeObjectsAndFarApartObjectsAreNotGrouped) {
  const std::vector<Eigen::Vector2d> wall = {Eigen::Vector2d(0.3, -1.0), Eigen::Vector2d(0.3, 1.0)};
  scan(kScanPeriod, {{1, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0},
                     {2, Eigen::Vector2d(0.3, 0.0), Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0, 1.2, wall},
                     {3, Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d::Zero(), ObstacleState::Static, 0.0}});
  ASSERT_EQ(groups_.groups().size(), 2u);  // the two legs, each alone; the wall in none
  for (const ObjectGroup& group : groups_.groups()) {
    ASSERT_EQ(group.members.size(), 1u);
    EXPECT_NE(group.members[0], 1u);
  }
}

TEST_F(GroupTrackerTest, PaperModeAndDisabledGroupingLeaveObjectsAlone) {
  for (const bool paper_mode : {true, false}) {
    rules_.mode = paper_mode ? ClassificationMode::PaperFaithful : ClassificationMode::RateIndependent;
    GroupTrackerParams params;
    params.enabled = paper_mode;  // the paper's eq. 16 alone, or grouping switched off
    groups_ = GroupTracker(params);
    Walker walker;
    std::vector<TrackedObject> objects;
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector2d left = walker.left, right = walker.right;
      walker.advance(kScanPeriod);
      objects = scan((k + 1) * kScanPeriod, {{1, walker.left, walker.left - left, ObstacleState::Moving, 1.0},
                                             {2, walker.right, walker.right - right, ObstacleState::Static, 1.0}});
    }
    EXPECT_TRUE(groups_.groups().empty());
    EXPECT_EQ(objects[1].state, ObstacleState::Static);
  }
}

}  // namespace
}  // namespace laser_moving_obstacles
