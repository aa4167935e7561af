#include <gtest/gtest.h>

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

/// A post in front of a wall 4 m away, seen from the origin before and after it moved; the check
/// remembers the scan before, at t = 0.
struct PostThatMoved {
  StaticSurfaceCheck check;
  Observation before, now;
  PostThatMoved(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius) {
    const std::vector<Shape> wall = {Shape::segment(Eigen::Vector2d(4, -3), Eigen::Vector2d(4, 3))};
    std::vector<Shape> before_world = wall, now_world = wall;
    before_world.push_back(Shape::circle(from, radius));
    now_world.push_back(Shape::circle(to, radius));
    before = observe(before_world, Pose2(), 1);
    check.remember(0.0, Pose2(), before.features, 1.0);
    now = observe(now_world, Pose2(), 2);
  }
};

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
  EXPECT_GT(check.seenBeforeFraction(now.features, now.features.objects[wall], now_pose, 0.5, 0.4, 0.03, kNoise), 0.9);
}

TEST(StaticSurfaceCheck, AMovedObjectWasNotThereBefore) {
  using V = Eigen::Vector2d;
  const PostThatMoved scene(V(2.0, 0.3), V(2.0, 0.0), 0.15);  // moved 0.3 m sideways
  const StaticSurfaceCheck& check = scene.check;
  const Observation& now = scene.now;
  const int person = objectAt(now.features, 0.0);
  ASSERT_GE(person, 0);
  EXPECT_LT(check.seenBeforeFraction(now.features, now.features.objects[person], Pose2(), 0.5, 0.4, 0.03, kNoise), 0.1);
  // The wall behind it was seen before.
  const int wall_object = objectAt(now.features, 0.6);
  ASSERT_GE(wall_object, 0);
  EXPECT_GT(check.seenBeforeFraction(now.features, now.features.objects[wall_object], Pose2(), 0.5, 0.4, 0.03, kNoise), 0.9);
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
  EXPECT_LT(check.seenBeforeFraction(observation.features, object, Pose2(), 1.0, 0.5, 0.03, kNoise), 0.0);
  check.remember(0.8, Pose2(), observation.features, 0.5);
  EXPECT_LT(check.seenBeforeFraction(observation.features, object, Pose2(), 1.0, 0.5, 0.03, kNoise), 0.0);
  // A scan exactly `age` older is not older than `age`, whatever the clock reads; one scan later it is.
  EXPECT_LT(check.seenBeforeFraction(observation.features, object, Pose2(), 1.3, 0.5, 0.03, kNoise), 0.0);
  EXPECT_GT(check.seenBeforeFraction(observation.features, object, Pose2(), 1.325, 0.5, 0.03, kNoise), 0.9);
  // Many scans later the ring keeps what one window needs and still answers.
  for (int k = 0; k < 200; ++k) check.remember(1.0 + 0.025 * k, Pose2(), observation.features, 0.5);
  EXPECT_GT(check.seenBeforeFraction(observation.features, object, Pose2(), 6.0, 0.5, 0.03, kNoise), 0.9);
  check.reset();
  EXPECT_LT(check.seenBeforeFraction(observation.features, object, Pose2(), 6.0, 0.5, 0.03, kNoise), 0.0);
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
  EXPECT_EQ(check.seenBeforeFraction(now.features, object, Pose2(), 0.5, 0.4, 0.03, kNoise), 0.0);

  // The same beams invalid (NaN) instead: nothing is known of the place.
  Observation invalid = before;
  for (float& range : invalid.ranges) {
    if (std::isinf(range)) range = std::numeric_limits<float>::quiet_NaN();
  }
  ScanPerception perception;
  const ScanFeatures& invalid_features = perception.process(ScanView(invalid.ranges, SyntheticScanner().geometry));
  check.reset();
  check.remember(0.0, Pose2(), invalid_features, 1.0);
  EXPECT_LT(check.seenBeforeFraction(now.features, object, Pose2(), 0.5, 0.4, 0.03, kNoise), 0.0);
}

TEST(StaticSurfaceCheck, AnObjectThatCameWhereTheScanSawThroughIsInFreeSpace) {
  using V = Eigen::Vector2d;
  // 0.5 m sideways: the scan saw the wall there.
  const PostThatMoved scene(V(2.0, 0.5), V(2.0, 0.0), 0.1);
  const StaticSurfaceCheck& check = scene.check;
  const Observation &before = scene.before, &now = scene.now;
  const int leg = objectAt(now.features, 0.0);
  ASSERT_GE(leg, 0);
  EXPECT_TRUE(check.enteredSpaceSeenEmpty(now.features, now.features.objects[leg], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, 3));
  // Not against a scan older than the largest age: the odometry between them is too uncertain.
  EXPECT_FALSE(check.enteredSpaceSeenEmpty(now.features, now.features.objects[leg], Pose2(), 0.5, 0.4, 0.45, 0.03, kNoise, 0.75, 3));
  // The wall, and a leg that did not move, are where the scan saw them.
  const int wall_object = objectAt(now.features, 0.6);
  ASSERT_GE(wall_object, 0);
  EXPECT_FALSE(check.enteredSpaceSeenEmpty(now.features, now.features.objects[wall_object], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, 3));
  const int old_place = objectAt(before.features, std::atan2(0.5, 2.0));
  ASSERT_GE(old_place, 0);
  EXPECT_FALSE(check.enteredSpaceSeenEmpty(before.features, before.features.objects[old_place], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, 3));
}

TEST(StaticSurfaceCheck, NeitherAHiddenPlaceNorANoReturnIsSeenFree) {
  using V = Eigen::Vector2d;
  // The leg stepped straight away from the sensor: its new place lay behind its old one.
  PostThatMoved scene(V(2.0, 0.0), V(2.5, 0.0), 0.1);
  StaticSurfaceCheck& check = scene.check;
  const Observation& now = scene.now;
  const std::vector<Shape> wall = {Shape::segment(V(4, -3), V(4, 3))};
  const int leg = objectAt(now.features, 0.0);
  ASSERT_GE(leg, 0);
  EXPECT_FALSE(check.enteredSpaceSeenEmpty(now.features, now.features.objects[leg], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, 3));
  // Beams that returned nothing (a dark surface, a grazing angle) do not show the place empty.
  StaticSurfaceCheck nothing_seen;
  nothing_seen.remember(0.0, Pose2(), observe({}, Pose2(), 1).features, 1.0);
  EXPECT_FALSE(nothing_seen.enteredSpaceSeenEmpty(now.features, now.features.objects[leg], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, 3));
  // Too few points checked: unknown.
  check.reset();
  check.remember(0.0, Pose2(), observe(wall, Pose2(), 1).features, 1.0);
  const std::size_t beams = now.features.objects[leg].beams.size();
  EXPECT_TRUE(check.enteredSpaceSeenEmpty(now.features, now.features.objects[leg], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, 3));
  EXPECT_FALSE(check.enteredSpaceSeenEmpty(now.features, now.features.objects[leg], Pose2(), 0.5, 0.4, 1.0, 0.03, kNoise, 0.75, beams + 1));
}
