#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "laser_moving_obstacles/core/scan_perception.h"
#include "laser_moving_obstacles/core/static_surface_check.h"
#include "synthetic_room.h"

using namespace laser_moving_obstacles;
using namespace laser_moving_obstacles::testing_support;

namespace {

struct Observation {
  std::vector<float> ranges;
  ScanFeatures features;
};

/// The scene seen from a sensor pose, through the perception.
Observation observe(const std::vector<Shape>& world, const Pose2& sensor_pose, unsigned seed) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  scanner.seed = seed;
  Observation observation;
  observation.ranges = scanner.scan(seenFrom(world, sensor_pose));
  ScanPerception perception;
  observation.features = perception.process(ScanView(observation.ranges, scanner.geometry));
  return observation;
}

/// Index of the object holding the beam nearest to a direction (sensor frame), or -1.
int objectAt(const ScanFeatures& features, double angle) {
  const std::uint32_t beam = SyntheticScanner().beamAt(angle);
  for (std::size_t o = 0; o < features.objects.size(); ++o) {
    for (std::uint32_t i = features.objects[o].beams.begin; i < features.objects[o].beams.end; ++i) {
      if (features.segment_beams[i] == beam) return static_cast<int>(o);
    }
  }
  return -1;
}

const RangeNoiseModel kNoise;

/// A fraction that is known, NaN where it is not (failing every comparison).
double known(const std::optional<double>& fraction) {
  return fraction.value_or(std::numeric_limits<double>::quiet_NaN());
}

/// Entry into space seen empty by the scans more than 0.4 s older (at most `max_age`), within 3 cm,
/// for 75 % of at least `min_checked` points.
FreeSpaceEntryCriteria entryCriteria(double max_age = 1.0, std::size_t min_checked = 3) {
  FreeSpaceEntryCriteria criteria;
  criteria.age = 0.4;
  criteria.max_age = max_age;
  criteria.tolerance = 0.03;
  criteria.noise = kNoise;
  criteria.fraction = 0.75;
  criteria.min_checked = min_checked;
  return criteria;
}

/// A wall 4 m away, seen from the origin.
std::vector<Shape> wallAhead() { return {Shape::segment(Eigen::Vector2d(4, -3), Eigen::Vector2d(4, 3))}; }

/// A post in front of the wall, seen from the origin before and after it moved; the check
/// remembers two scans before, at t = -0.1 and t = 0.
struct PostThatMoved {
  StaticSurfaceCheck check;
  Observation before, now;
  PostThatMoved(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius) {
    std::vector<Shape> before_world = wallAhead(), now_world = wallAhead();
    before_world.push_back(Shape::circle(from, radius));
    now_world.push_back(Shape::circle(to, radius));
    check.remember(-0.1, Pose2(), observe(before_world, Pose2(), 3).features, 1.0);
    before = observe(before_world, Pose2(), 1);
    check.remember(0.0, Pose2(), before.features, 1.0);
    now = observe(now_world, Pose2(), 2);
  }
};

/// A post in front of the wall, seen from the origin, and the index of its object (-1: not seen).
struct PostAhead {
  std::vector<Shape> world = wallAhead();
  Observation now;
  int post = -1;
  PostAhead(const Eigen::Vector2d& centre, double radius) {
    world.push_back(Shape::circle(centre, radius));
    now = observe(world, Pose2(), 2);
    post = objectAt(now.features, 0.0);
  }
};

/// The check remembering the given scans, at t = -0.1 and t = 0.
StaticSurfaceCheck remembering(const ScanFeatures& earlier, const ScanFeatures& older) {
  StaticSurfaceCheck check;
  check.remember(-0.1, Pose2(), earlier, 1.0);
  check.remember(0.0, Pose2(), older, 1.0);
  return check;
}

}  // namespace

TEST(StaticSurfaceCheck, AWallWhoseVisibleEndSlidesWasSeenBefore) {
  // The sensor drives 0.5 m along a wall whose near end is cut by the field of view: the end
  // slides, the wall stays.
  using V = Eigen::Vector2d;
  const std::vector<Shape> world = {Shape::segment(V(-5, 2), V(8, 2))};
  StaticSurfaceCheck check;
  const Observation before = observe(world, Pose2(0, 0, 0), 1);
  check.remember(0.0, Pose2(0, 0, 0), before.features, 1.0);
  const Pose2 now_pose(0.5, 0, 0);
  const Observation now = observe(world, now_pose, 2);
  const int wall = objectAt(now.features, M_PI / 2);
  ASSERT_GE(wall, 0);
  EXPECT_GT(known(check.fractionOnSurfaceSeenBefore(now.features, now.features.objects[wall], now_pose, 0.5, 0.4, 0.03, kNoise)), 0.9);
}

TEST(StaticSurfaceCheck, AMovedObjectWasNotThereBefore) {
  using V = Eigen::Vector2d;
  const PostThatMoved scene(V(2.0, 0.3), V(2.0, 0.0), 0.15);  // moved 0.3 m sideways
  const StaticSurfaceCheck& check = scene.check;
  const Observation& now = scene.now;
  const int person = objectAt(now.features, 0.0);
  ASSERT_GE(person, 0);
  EXPECT_LT(known(check.fractionOnSurfaceSeenBefore(now.features, now.features.objects[person], Pose2(), 0.5, 0.4, 0.03, kNoise)), 0.1);
  // The wall behind it was seen before.
  const int wall_object = objectAt(now.features, 0.6);
  ASSERT_GE(wall_object, 0);
  EXPECT_GT(known(check.fractionOnSurfaceSeenBefore(now.features, now.features.objects[wall_object], Pose2(), 0.5, 0.4, 0.03, kNoise)), 0.9);
}

TEST(StaticSurfaceCheck, UsesAScanOldEnoughAndForgetsOlderOnes) {
  using V = Eigen::Vector2d;
  const std::vector<Shape> wall = {Shape::segment(V(4, -3), V(4, 3))};
  std::vector<Shape> world = wall;
  world.push_back(Shape::circle(V(2.0, 0.0), 0.15));
  StaticSurfaceCheck check;
  const Observation observation = observe(world, Pose2(), 1);
  const int post = objectAt(observation.features, 0.0);
  ASSERT_GE(post, 0);
  const ScanObject& object = observation.features.objects[post];
  // Nothing remembered, or nothing old enough: unknown.
  EXPECT_FALSE(check.fractionOnSurfaceSeenBefore(observation.features, object, Pose2(), 1.0, 0.5, 0.03, kNoise));
  check.remember(0.8, Pose2(), observation.features, 0.5);
  EXPECT_FALSE(check.fractionOnSurfaceSeenBefore(observation.features, object, Pose2(), 1.0, 0.5, 0.03, kNoise));
  // A scan exactly `age` older is not older than `age`, whatever the clock reads; one scan later it is.
  EXPECT_FALSE(check.fractionOnSurfaceSeenBefore(observation.features, object, Pose2(), 1.3, 0.5, 0.03, kNoise));
  EXPECT_GT(known(check.fractionOnSurfaceSeenBefore(observation.features, object, Pose2(), 1.325, 0.5, 0.03, kNoise)), 0.9);
  // Many scans later the ring keeps what one window needs and still answers.
  for (int k = 0; k < 200; ++k) check.remember(1.0 + 0.025 * k, Pose2(), observation.features, 0.5);
  EXPECT_GT(known(check.fractionOnSurfaceSeenBefore(observation.features, object, Pose2(), 6.0, 0.5, 0.03, kNoise)), 0.9);
  check.reset();
  EXPECT_FALSE(check.fractionOnSurfaceSeenBefore(observation.features, object, Pose2(), 6.0, 0.5, 0.03, kNoise));
}

TEST(StaticSurfaceCheck, ABeamThatReturnedNothingSawThePlaceFree) {
  // No wall behind the person: where they stand now, the older scan's beams went on to range_max
  // without a return (REP-117 +inf). That place was seen free, not unknown.
  using V = Eigen::Vector2d;
  StaticSurfaceCheck check;
  const Observation before = observe({Shape::circle(V(2.0, 0.6), 0.15)}, Pose2(), 1);
  check.remember(0.0, Pose2(), before.features, 1.0);
  const Observation now = observe({Shape::circle(V(2.0, 0.0), 0.15)}, Pose2(), 2);
  const int person = objectAt(now.features, 0.0);
  ASSERT_GE(person, 0);
  const ScanObject& object = now.features.objects[person];
  EXPECT_EQ(known(check.fractionOnSurfaceSeenBefore(now.features, object, Pose2(), 0.5, 0.4, 0.03, kNoise)), 0.0);

  // The same beams invalid (NaN) instead: nothing is known of the place.
  Observation invalid = before;
  for (float& range : invalid.ranges) {
    if (std::isinf(range)) range = std::numeric_limits<float>::quiet_NaN();
  }
  ScanPerception perception;
  const ScanFeatures& invalid_features = perception.process(ScanView(invalid.ranges, SyntheticScanner().geometry));
  check.reset();
  check.remember(0.0, Pose2(), invalid_features, 1.0);
  EXPECT_FALSE(check.fractionOnSurfaceSeenBefore(now.features, object, Pose2(), 0.5, 0.4, 0.03, kNoise));
}

TEST(StaticSurfaceCheck, AnObjectThatCameWhereTheScanSawThroughIsInFreeSpace) {
  using V = Eigen::Vector2d;
  // 0.5 m sideways: the scan saw the wall there.
  const PostThatMoved scene(V(2.0, 0.5), V(2.0, 0.0), 0.1);
  const StaticSurfaceCheck& check = scene.check;
  const Observation &before = scene.before, &now = scene.now;
  const int leg = objectAt(now.features, 0.0);
  ASSERT_GE(leg, 0);
  EXPECT_TRUE(check.freeSpaceEntryCheckedPoints(now.features, now.features.objects[leg], Pose2(), 0.5, entryCriteria()));
  // Not against a scan older than the largest age: the odometry between them is too uncertain.
  EXPECT_FALSE(check.freeSpaceEntryCheckedPoints(now.features, now.features.objects[leg], Pose2(), 0.5, entryCriteria(0.45, 3)));
  // The wall, and a leg that did not move, are where the scan saw them.
  const int wall_object = objectAt(now.features, 0.6);
  ASSERT_GE(wall_object, 0);
  EXPECT_FALSE(check.freeSpaceEntryCheckedPoints(now.features, now.features.objects[wall_object], Pose2(), 0.5, entryCriteria()));
  const int old_place = objectAt(before.features, std::atan2(0.5, 2.0));
  ASSERT_GE(old_place, 0);
  EXPECT_FALSE(check.freeSpaceEntryCheckedPoints(before.features, before.features.objects[old_place], Pose2(), 0.5, entryCriteria()));
}

TEST(StaticSurfaceCheck, NeitherAHiddenPlaceNorANoReturnIsSeenFree) {
  using V = Eigen::Vector2d;
  // The leg stepped straight away from the sensor: its new place lay behind its old one.
  PostThatMoved scene(V(2.0, 0.0), V(2.5, 0.0), 0.1);
  StaticSurfaceCheck& check = scene.check;
  const Observation& now = scene.now;
  const int leg = objectAt(now.features, 0.0);
  ASSERT_GE(leg, 0);
  const ScanObject& object = now.features.objects[leg];
  EXPECT_FALSE(check.freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5, entryCriteria()));
  // Beams that returned nothing (a dark surface, a grazing angle) do not show the place empty.
  const ScanFeatures nothing = observe({}, Pose2(), 1).features;
  EXPECT_FALSE(remembering(nothing, nothing).freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5, entryCriteria()));
  // Too few points checked: unknown.
  const StaticSurfaceCheck wall_seen =
      remembering(observe(wallAhead(), Pose2(), 3).features, observe(wallAhead(), Pose2(), 1).features);
  EXPECT_TRUE(wall_seen.freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5, entryCriteria()));
  EXPECT_FALSE(wall_seen.freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5,
                                                     entryCriteria(1.0, object.beams.size() + 1)));
  // Only one scan remembered: the one before it is missing.
  StaticSurfaceCheck one_scan;
  one_scan.remember(0.0, Pose2(), observe(wallAhead(), Pose2(), 1).features, 1.0);
  EXPECT_FALSE(one_scan.freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5, entryCriteria()));
}

TEST(StaticSurfaceCheck, ABeamWithoutReturnNeitherShowsNorHidesEmptySpace) {
  // A post stands where the wall was seen through, by scans in which every other beam returned
  // nothing (dropouts on a far wall): the beams that returned still show the place empty.
  const PostAhead scene(Eigen::Vector2d(2.0, 0.0), 0.1);
  ASSERT_GE(scene.post, 0);
  Observation earlier = observe(wallAhead(), Pose2(), 3), older = observe(wallAhead(), Pose2(), 1);
  ScanPerception perception;
  const ScanGeometry geometry = SyntheticScanner().geometry;
  for (std::size_t beam = 0; beam < older.ranges.size(); beam += 2) {
    earlier.ranges[beam] = std::numeric_limits<float>::infinity();
    older.ranges[beam] = std::numeric_limits<float>::infinity();
  }
  const ScanFeatures earlier_features = perception.process(ScanView(earlier.ranges, geometry));
  const ScanFeatures older_features = perception.process(ScanView(older.ranges, geometry));
  EXPECT_TRUE(remembering(earlier_features, older_features)
                  .freeSpaceEntryCheckedPoints(scene.now.features, scene.now.features.objects[scene.post], Pose2(),
                                               0.5, entryCriteria()));
}

TEST(StaticSurfaceCheck, AThinPostMissedByOneScanDidNotEnterSpaceSeenEmpty) {
  // A 3 cm post 3 m away; one scan misses it whole (every beam beside it, or a mixed pixel), the
  // scans before and after see it. Only two scans missing it in a row show its place empty.
  const PostAhead scene(Eigen::Vector2d(3.0, 0.0), 0.015);
  ASSERT_GE(scene.post, 0);
  const Observation& now = scene.now;
  const ScanObject& object = now.features.objects[scene.post];
  const ScanFeatures seen = observe(scene.world, Pose2(), 3).features, missed = observe(wallAhead(), Pose2(), 1).features;
  EXPECT_FALSE(remembering(seen, missed).freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5, entryCriteria(1.0, 2)));
  EXPECT_TRUE(remembering(missed, missed).freeSpaceEntryCheckedPoints(now.features, object, Pose2(), 0.5, entryCriteria(1.0, 2)));
}

TEST(NearestBeam, IsTheBeamOfTheArcTangent) {
  // Random points all around, and points on the bisectors of two beams and within a hair of
  // them: the beam is that of lround((atan2(y, x) - angle_min) / angle_increment), every time.
  ScanGeometry hokuyo;
  hokuyo.angle_min = -2.35619449f;
  hokuyo.angle_increment = 0.00436332313f;
  ScanGeometry all_around;
  all_around.angle_min = static_cast<float>(-M_PI);
  all_around.angle_increment = static_cast<float>(2.0 * M_PI / 1440.0);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), range(0.05, 40.0), offset(-3e-6, 3e-6);
  std::uniform_int_distribution<int> beam(-2, 1442);
  std::size_t checked = 0;
  for (const ScanGeometry& geometry : {hokuyo, all_around}) {
    const auto expected = [&](const Eigen::Vector2d& point) {
      return std::lround((std::atan2(point.y(), point.x()) - geometry.angle_min) / geometry.angle_increment);
    };
    for (int k = 0; k < 100000; ++k) {
      const double r = range(random);
      const double a = angle(random);
      const double bisector = geometry.angle_min + (beam(random) + 0.5) * static_cast<double>(geometry.angle_increment);
      for (const double direction : {a, bisector, bisector + offset(random), bisector + 1e-12 * offset(random)}) {
        const Eigen::Vector2d point(r * std::cos(direction), r * std::sin(direction));
        ASSERT_EQ(nearestBeam(geometry, point), expected(point)) << direction;
        ++checked;
      }
    }
    // On the axes, behind the sensor, with signed zeros.
    for (const Eigen::Vector2d& point : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(-1.0, -0.0),
                                         Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.0, -1.0), Eigen::Vector2d(-2.0, 2.0),
                                         Eigen::Vector2d(3.0, -3.0), Eigen::Vector2d(-0.0, -0.0)})
      EXPECT_EQ(nearestBeam(geometry, point), expected(point)) << point.transpose();
  }
  EXPECT_EQ(checked, 800000u);
  // No direction, or a beam spacing so fine that the bearing lies beyond any count of beams.
  EXPECT_EQ(nearestBeam(hokuyo, Eigen::Vector2d(std::nan(""), 1.0)), kNoNearBeam);
  ScanGeometry hair_spaced = hokuyo;
  hair_spaced.angle_increment = 1e-30f;
  EXPECT_EQ(nearestBeam(hair_spaced, Eigen::Vector2d(-1.0, 1.0)), kNoNearBeam);
}
