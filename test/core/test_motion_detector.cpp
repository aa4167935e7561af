#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "synthetic_room.h"

namespace laser_moving_obstacles {
namespace {

using testing_support::furnishedRoom;
using testing_support::seenFrom;
using testing_support::Shape;
using testing_support::SyntheticScanner;

/// One of the paper's four test scenarios in the furnished room, 40 Hz UTM-30LX with 1 cm noise.
struct Scenario {
  bool robot_moves = false;
  bool obstacle_moves = false;
};

struct ScenarioResult {
  int scans = 0;
  double latency = std::numeric_limits<double>::infinity();  ///< s from motion onset to MOVING
  int moving_scans_missed = 0;     ///< scans after the first MOVING, while moving, not MOVING
  int false_moving_objects = 0;    ///< MOVING objects away from the obstacle, summed over scans
  int fallbacks = 0;
  Pose2 odometry_error;
};

constexpr double kRate = 40.0;           // Hz
constexpr double kDuration = 4.0;        // s
constexpr double kOnset = 1.5;           // s, when the obstacle starts to move
constexpr double kObstacleSpeed = 1.0;   // m/s
constexpr double kObstacleRadius = 0.15; // m, a person's torso or a pair of legs

Eigen::Vector2d obstacleAt(const Scenario& scenario, double t) {
  const double travelled = scenario.obstacle_moves && t > kOnset ? kObstacleSpeed * (t - kOnset) : 0.0;
  return Eigen::Vector2d(0.5, -1.8 + travelled);
}

Pose2 robotAt(const Scenario& scenario, double t) {
  const Pose2 start(-2.5, 0.3, 0.0);
  return scenario.robot_moves ? start * Pose2(0.5 * t, 0.0, 0.1 * t) : start;
}

ScenarioResult run(const Scenario& scenario) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  ScanPerception perception;
  MotionDetector detector;
  ScenarioResult result;
  const Pose2 odom_origin = robotAt(scenario, 0.0);
  for (int scan = 0; scan <= static_cast<int>(kDuration * kRate); ++scan) {
    const double t = scan / kRate;
    std::vector<Shape> world = furnishedRoom();
    const Eigen::Vector2d obstacle = obstacleAt(scenario, t);
    world.push_back(Shape::circle(obstacle, kObstacleRadius));
    scanner.seed = static_cast<unsigned>(scan + 1);
    const Pose2 sensor = robotAt(scenario, t);
    const std::vector<float> ranges = scanner.scan(seenFrom(world, sensor));
    const ScanFeatures& features = perception.process(ScanView(ranges, scanner.geometry));
    const DetectionResult& detection = detector.process(features, t);
    ++result.scans;
    result.fallbacks += isFallback(detection.odometry.status);

    const Eigen::Vector2d obstacle_in_odom = odom_origin.inverse().transform(obstacle);
    bool obstacle_moving = false, obstacle_seen = false;
    for (const TrackedObject& object : detection.objects) {
      const double distance = (object.position - obstacle_in_odom).norm();
      if (distance < 2.0 * kObstacleRadius) {
        obstacle_seen = true;
        obstacle_moving |= object.state == ObstacleState::Moving;
      } else if (distance > 4.0 * kObstacleRadius && object.state == ObstacleState::Moving) {
        ++result.false_moving_objects;
      }
    }
    const bool obstacle_is_moving = scenario.obstacle_moves && t > kOnset;
    if (obstacle_moving && std::isinf(result.latency)) result.latency = t - kOnset;
    if (obstacle_is_moving && obstacle_seen && !obstacle_moving && std::isfinite(result.latency))
      ++result.moving_scans_missed;
    if (!obstacle_is_moving && obstacle_moving) ++result.false_moving_objects;
    result.odometry_error = (odom_origin.inverse() * sensor).inverse() * detection.odometry.pose;
  }
  return result;
}

void expectScenario(const Scenario& scenario) {
  const ScenarioResult result = run(scenario);
  EXPECT_EQ(result.false_moving_objects, 0);
  EXPECT_EQ(result.fallbacks, 0);
  EXPECT_LT(result.odometry_error.distance(), 0.03);
  EXPECT_LT(std::fabs(result.odometry_error.yaw), 0.01);
  if (scenario.obstacle_moves) {
    EXPECT_GE(result.latency, 0.0);
    EXPECT_LE(result.latency, 0.5);
    EXPECT_EQ(result.moving_scans_missed, 0);
  } else {
    EXPECT_TRUE(std::isinf(result.latency));
  }
}

/// (id, state) of every object, scan by scan, of the moving robot and obstacle with the scans
/// stamped from `clock_start` (s).
std::vector<std::vector<std::pair<std::uint32_t, ObstacleState>>> statesWithTheClockFrom(double clock_start) {
  const Scenario scenario{true, true};
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  ScanPerception perception;
  MotionDetector detector;
  std::vector<std::vector<std::pair<std::uint32_t, ObstacleState>>> states;
  for (int scan = 0; scan <= static_cast<int>(kDuration * kRate); ++scan) {
    const double t = scan / kRate;
    std::vector<Shape> world = furnishedRoom();
    world.push_back(Shape::circle(obstacleAt(scenario, t), kObstacleRadius));
    scanner.seed = static_cast<unsigned>(scan + 1);
    const std::vector<float> ranges = scanner.scan(seenFrom(world, robotAt(scenario, t)));
    const DetectionResult& detection =
        detector.process(perception.process(ScanView(ranges, scanner.geometry)), clock_start + t);
    states.emplace_back();
    for (const TrackedObject& object : detection.objects) states.back().emplace_back(object.id, object.state);
  }
  return states;
}

TEST(MotionDetectorScenario, WhatTheClockReadsChangesNoState) {
  // A robot's clock reads about 1.7e9 s, where a double resolves 2.4e-7 s: a duration that should
  // equal a rule's threshold (eight 25 ms scans for min_observation_time) falls on either side.
  const auto from_zero = statesWithTheClockFrom(0.0);
  const auto from_robot_clock = statesWithTheClockFrom(1.7e9);
  ASSERT_EQ(from_robot_clock.size(), from_zero.size());
  for (std::size_t scan = 0; scan < from_zero.size(); ++scan)
    EXPECT_EQ(from_robot_clock[scan], from_zero[scan]) << "scan " << scan;
}

TEST(MotionDetectorScenario, StaticRobotStaticScene) { expectScenario({false, false}); }
TEST(MotionDetectorScenario, MovingRobotStaticScene) { expectScenario({true, false}); }
TEST(MotionDetectorScenario, StaticRobotMovingObstacle) { expectScenario({false, true}); }
TEST(MotionDetectorScenario, MovingRobotMovingObstacle) { expectScenario({true, true}); }

ScanFeatures roomFeatures(ScanPerception& perception, const SyntheticScanner& scanner, const Pose2& pose) {
  const std::vector<float> ranges = scanner.scan(seenFrom(furnishedRoom(), pose));
  return perception.process(ScanView(ranges, scanner.geometry));
}

/// s from the start of a leg's swing (a post of `radius`, 6 cm by default, that sets off sideways
/// at 2 m/s 3.7 m from the standing robot) to its first MOVING report; +inf when never.
/// `false_moving`: MOVING reports elsewhere, summed over the scans.
double swingLatency(const MotionDetectorParams& params, int& false_moving, double radius = 0.06) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  ScanPerception perception;
  MotionDetector detector(params);
  const Pose2 sensor(-2.5, 0.3, 0.0);
  false_moving = 0;
  for (int scan = 0; scan <= static_cast<int>(2.0 * kRate); ++scan) {
    const double t = scan / kRate;
    const Eigen::Vector2d leg(0.5, -1.8 + (t > kOnset ? 2.0 * (t - kOnset) : 0.0));
    std::vector<Shape> world = furnishedRoom();
    world.push_back(Shape::circle(leg, radius));
    scanner.seed = static_cast<unsigned>(scan + 1);
    const std::vector<float> ranges = scanner.scan(seenFrom(world, sensor));
    const DetectionResult& detection = detector.process(perception.process(ScanView(ranges, scanner.geometry)), t);
    const Eigen::Vector2d leg_in_odom = sensor.inverse().transform(leg);
    for (const TrackedObject& object : detection.objects) {
      if (object.state != ObstacleState::Moving) continue;
      if ((object.position - leg_in_odom).norm() > 0.2) {
        ++false_moving;
      } else if (t <= kOnset) {
        ++false_moving;
      } else {
        return t - kOnset;
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(MotionDetector, ALegEnteringSpaceSeenEmptyIsMovingBeforeItsDisplacementsTellIt) {
  MotionDetectorParams without;
  without.free_space_entry_fraction = 2.0;  // never
  int false_with = 0, false_without = 0;
  const double with_rule = swingLatency(MotionDetectorParams(), false_with);
  const double without_rule = swingLatency(without, false_without);
  EXPECT_EQ(false_with, 0);
  EXPECT_EQ(false_without, 0);
  // One free_space_entry_age after the swing starts it has left the place the scan saw it in; a
  // lone leg is reported once its motion is confirmed.
  const MotionDetectorParams defaults;
  EXPECT_LE(with_rule, defaults.free_space_entry_age + defaults.moving_confirmation_time + 0.05);
  EXPECT_LT(with_rule, without_rule);
}

TEST(MotionDetector, ANarrowLegSeenByTwoBeamsIsMovingOnEnteringSpaceSeenEmpty) {
  // A 3 cm post 3.7 m away, seen by two beams.
  MotionDetectorParams without;
  without.free_space_entry_fraction = 2.0;  // never
  int false_with = 0, false_without = 0;
  const double with_rule = swingLatency(MotionDetectorParams(), false_with, 0.015);
  const double without_rule = swingLatency(without, false_without, 0.015);
  EXPECT_EQ(false_with, 0);
  EXPECT_EQ(false_without, 0);
  const MotionDetectorParams defaults;
  EXPECT_LE(with_rule, defaults.free_space_entry_age + defaults.moving_confirmation_time + 0.075);
  EXPECT_LT(with_rule, without_rule);
}

/// MOVING reports, summed over 1.5 s of scans, of a standing robot that sees a 4 cm post 3.7 m
/// away. In scan 40 the post's beams return from the wall behind it, and two stray returns side by
/// side show up `offset` beams beside it, where the scans before saw the wall.
int movingReportsWithAStrayPair(std::size_t offset) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  ScanPerception perception;
  MotionDetector detector;
  const Pose2 sensor(-2.5, 0.3, 0.0);
  const Eigen::Vector2d post(0.5, -1.8);
  const Eigen::Vector2d post_in_sensor = sensor.inverse().transform(post);
  const std::size_t post_beam = scanner.beamAt(std::atan2(post_in_sensor.y(), post_in_sensor.x()));
  const float post_range = static_cast<float>(post_in_sensor.norm());
  std::vector<Shape> world = furnishedRoom();
  world.push_back(Shape::circle(post, 0.02));
  int moving = 0;
  for (int scan = 0; scan <= static_cast<int>(1.5 * kRate); ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    std::vector<float> ranges = scanner.scan(seenFrom(world, sensor));
    if (scan == 40) {
      const float wall = ranges[post_beam + 12];
      for (std::size_t beam = post_beam - 3; beam <= post_beam + 3; ++beam)
        if (ranges[beam] < post_range + 0.2f) ranges[beam] = wall;
      ranges[post_beam + offset] = post_range;
      ranges[post_beam + offset + 1] = post_range + 0.01f;
    }
    const DetectionResult& detection = detector.process(perception.process(ScanView(ranges, scanner.geometry)), scan / kRate);
    for (const TrackedObject& object : detection.objects) moving += object.state == ObstacleState::Moving;
  }
  return moving;
}

TEST(MotionDetector, TwoStrayReturnsWhereTheScansSawThroughAreNotMoving) {
  // The pair takes over the post's track for a scan; two points in space seen empty count only
  // when they entered in the scan before too.
  for (std::size_t offset : {4, 6}) EXPECT_EQ(movingReportsWithAStrayPair(offset), 0) << "offset " << offset;
}

TEST(MotionDetector, ABoardSeenWholeAtLastAfterItsEdgeIsNotMoving) {
  // A 0.6 m board 3.7 m from the standing robot, of which for a second only the near edge returns
  // (a dark surface, or one the scan plane grazes); the other beams see through to the wall
  // behind. Then all of it returns, mostly where the scans before saw empty and no scan saw a
  // surface. Its track, kept by the edge, has not moved: nothing entered that space.
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  ScanPerception perception;
  MotionDetector detector;
  const Pose2 sensor(-2.5, 0.3, 0.0);
  const Eigen::Vector2d near_end(0.5, -1.5), far_end(0.5, -2.1);
  const auto beamOf = [&](const Eigen::Vector2d& point) {
    const Eigen::Vector2d in_sensor = sensor.inverse().transform(point);
    return scanner.beamAt(std::atan2(in_sensor.y(), in_sensor.x()));
  };
  const std::size_t first = std::min(beamOf(near_end), beamOf(far_end));
  const std::size_t last = std::max(beamOf(near_end), beamOf(far_end));
  std::vector<Shape> world = furnishedRoom();
  world.push_back(Shape::segment(near_end, far_end));
  int moving = 0;
  for (int scan = 0; scan <= static_cast<int>(1.5 * kRate); ++scan) {
    scanner.seed = static_cast<unsigned>(scan + 1);
    std::vector<float> ranges = scanner.scan(seenFrom(world, sensor));
    if (scan < 40) {
      const std::vector<float> behind = scanner.scan(seenFrom(furnishedRoom(), sensor));
      for (std::size_t beam = first; beam + 4 <= last; ++beam) ranges[beam] = behind[beam];
    }
    const DetectionResult& detection =
        detector.process(perception.process(ScanView(ranges, scanner.geometry)), scan / kRate);
    for (const TrackedObject& object : detection.objects) moving += object.state == ObstacleState::Moving;
  }
  EXPECT_EQ(moving, 0);
}

TEST(MotionDetector, TimeGoingBackwardsResetsAndADuplicateStampIsSkipped) {
  SyntheticScanner scanner;
  ScanPerception perception;
  MotionDetector detector;
  EXPECT_EQ(detector.process(roomFeatures(perception, scanner, Pose2()), 10.0).reset, DetectorReset::FirstScan);
  const auto& moved = detector.process(roomFeatures(perception, scanner, Pose2(0.05, 0.0, 0.0)), 10.1);
  EXPECT_EQ(moved.reset, DetectorReset::None);
  EXPECT_NEAR(moved.odometry.pose.x, 0.05, 0.01);
  const std::uint32_t id = moved.objects.at(0).id;
  EXPECT_TRUE(detector.process(roomFeatures(perception, scanner, Pose2(0.05, 0.0, 0.0)), 10.1).skipped);
  const auto& looped = detector.process(roomFeatures(perception, scanner, Pose2(0.05, 0.0, 0.0)), 2.0);
  EXPECT_EQ(looped.reset, DetectorReset::TimeWentBackwards);
  EXPECT_EQ(looped.odometry.status, OdometryStatus::First);
  EXPECT_EQ(looped.odometry.pose.distance(), 0.0);
  for (const TrackedObject& object : looped.objects) EXPECT_NE(object.id, id);
  const auto& gap = detector.process(roomFeatures(perception, scanner, Pose2(0.05, 0.0, 0.0)), 60.0);
  EXPECT_EQ(gap.reset, DetectorReset::LongGap);
  for (const TrackedObject& object : gap.objects) EXPECT_EQ(object.observations, 1u);
}

TEST(MotionDetector, EmptyAndResizedScansKeepItRunning) {
  SyntheticScanner scanner;
  ScanPerception perception;
  MotionDetector detector;
  detector.process(roomFeatures(perception, scanner, Pose2()), 0.0);
  const auto& empty = detector.process(ScanFeatures(), 0.025);
  EXPECT_TRUE(empty.objects.empty());
  EXPECT_TRUE(empty.moving_beams.empty());
  EXPECT_EQ(empty.odometry.status, OdometryStatus::TooFewPoints);
  SyntheticScanner coarse;  // the same scanner at half the resolution
  coarse.beams = 541;
  coarse.geometry.angle_increment *= 2.0f;
  const auto& resized = detector.process(roomFeatures(perception, coarse, Pose2()), 0.05);
  EXPECT_FALSE(resized.objects.empty());
  EXPECT_NEAR(resized.odometry.pose.distance(), 0.0, 0.01);
}

TEST(MotionDetector, BeamsOfMovingObjectsAreListed) {
  SyntheticScanner scanner;
  ScanPerception perception;
  MotionDetector detector;
  const DetectionResult* last = nullptr;
  for (int scan = 0; scan <= 40; ++scan) {
    const double t = scan / kRate;
    std::vector<Shape> world = furnishedRoom();
    world.push_back(Shape::circle(Eigen::Vector2d(0.5, -1.8 + 1.0 * t), kObstacleRadius));
    const std::vector<float> ranges = scanner.scan(world);
    last = &detector.process(perception.process(ScanView(ranges, scanner.geometry)), t);
  }
  ASSERT_FALSE(last->moving_beams.empty());
  const Eigen::Vector2d centre(0.5, -0.8);
  for (std::uint32_t beam : last->moving_beams) {
    const double angle = scanner.angle(beam);
    const std::vector<float> ranges = scanner.scan({Shape::circle(centre, kObstacleRadius)});
    EXPECT_TRUE(std::isfinite(ranges[beam])) << "beam " << beam << " at " << angle << " rad is not on the obstacle";
  }
  EXPECT_GT(last->timings.total(), 0.0);
}

// A person walks at 1 m/s along x = 1.6 m. Behind a board (at x = 0.8 m, 0.5 m wide) they are
// hidden from about 1.25 s to 1.95 s; or, without the board, they vanish at 1.0 s in the open.
// Returns, per scan from 1.0 s to 1.75 s, the hidden reports near where they walk.
std::vector<int> hiddenReportsOfAWalker(MotionDetectorParams params, bool behind_board) {
  SyntheticScanner scanner;
  ScanPerception perception;
  MotionDetector detector(params);
  const Eigen::Vector2d start(1.6, -1.6), velocity(0.0, 1.0);
  std::vector<int> hidden_near;
  for (int scan = 0; scan <= 70; ++scan) {
    const double t = scan / kRate;
    std::vector<Shape> world = furnishedRoom();
    const Eigen::Vector2d centre = start + velocity * t;
    if (behind_board) world.push_back(Shape::segment(Eigen::Vector2d(0.8, -0.25), Eigen::Vector2d(0.8, 0.25)));
    if (behind_board || t < 1.0) world.push_back(Shape::circle(centre, kObstacleRadius));
    scanner.seed = static_cast<unsigned>(scan + 1);
    const DetectionResult& result =
        detector.process(perception.process(ScanView(scanner.scan(world), scanner.geometry)), t);
    if (t < 1.0) {
      EXPECT_TRUE(result.hidden_objects.empty()) << "at " << t << " s";
      continue;
    }
    int near = 0;
    for (const TrackedObject& object : result.hidden_objects) {
      EXPECT_EQ(object.state, ObstacleState::Moving);
      // Moved on up to the reach, then held while the person walks on.
      near += (object.position - centre).norm() < 0.5;
    }
    EXPECT_EQ(near, static_cast<int>(result.hidden_objects.size())) << "a hidden report far from the walker at " << t;
    hidden_near.push_back(near);
  }
  return hidden_near;
}

TEST(MotionDetector, AWalkerBehindABoardIsReportedHiddenForTheMemory) {
  MotionDetectorParams params;
  params.hidden.memory = 0.5;
  const std::vector<int> hidden = hiddenReportsOfAWalker(params, true);
  // One report at a time, in a single run that lasts the memory (20 scans at 40 Hz).
  int reports = 0, runs = 0;
  for (std::size_t k = 0; k < hidden.size(); ++k) {
    EXPECT_LE(hidden[k], 1);
    reports += hidden[k];
    runs += hidden[k] > 0 && (k == 0 || hidden[k - 1] == 0);
  }
  EXPECT_EQ(runs, 1);
  EXPECT_EQ(reports, 20);
}

TEST(MotionDetector, AWalkerWhoVanishesInTheOpenIsNotReportedHidden) {
  // The beams pass where they would be and reach the wall behind: nothing hides them there.
  for (int near : hiddenReportsOfAWalker(MotionDetectorParams(), false)) EXPECT_EQ(near, 0);
}

TEST(MotionDetector, NothingIsReportedHiddenInThePaperModeOrWithoutMemory) {
  MotionDetectorParams paper;
  paper.tracker.mode = ClassificationMode::PaperFaithful;
  for (int near : hiddenReportsOfAWalker(paper, true)) EXPECT_EQ(near, 0);
  MotionDetectorParams no_memory;
  no_memory.hidden.memory = 0.0;
  for (int near : hiddenReportsOfAWalker(no_memory, true)) EXPECT_EQ(near, 0);
}

// The sensor turns in place, clockwise at `turn_rate` (rad/s), 0.15 m ahead of the turning axis as
// on a robot. A pillar of `radius` (m), `distance` (m) away and first just behind the scan's edge
// (-135 deg), comes into view there. Counts the scans in which an object within 0.3 m of the
// pillar is MOVING.
int scansWithAPillarComingIntoViewMoving(double turn_rate, double radius, double distance) {
  SyntheticScanner scanner;
  scanner.noise_sigma = 0.01;
  ScanPerception perception;
  MotionDetector detector;
  const Pose2 robot(-1.0, 0.5, 0.0), mount(0.15, 0.0, 0.0);
  const Eigen::Vector2d pillar = robot.transform(distance * Eigen::Vector2d(std::cos(-2.5), std::sin(-2.5)));
  const Pose2 odom_origin = robot * mount;
  const Eigen::Vector2d pillar_in_odom = odom_origin.inverse().transform(pillar);
  int moving_scans = 0;
  for (int scan = 0; scan <= 60; ++scan) {
    const double t = scan / kRate;
    const Pose2 sensor = robot * Pose2(0.0, 0.0, -turn_rate * t) * mount;
    std::vector<Shape> world = furnishedRoom();
    world.push_back(Shape::circle(pillar, radius));
    scanner.seed = static_cast<unsigned>(scan + 1);
    const DetectionResult& result =
        detector.process(perception.process(ScanView(scanner.scan(seenFrom(world, sensor)), scanner.geometry)), t);
    bool pillar_moving = false;
    for (const TrackedObject& object : result.objects)
      pillar_moving |= (object.position - pillar_in_odom).norm() < 0.3 && object.state == ObstacleState::Moving;
    moving_scans += pillar_moving;
  }
  return moving_scans;
}

TEST(MotionDetector, AStaticObjectComingIntoViewAtTheScansEdgeIsNotMoving) {
  // Seen in part at the edge, more of the pillar shows as the sensor turns: its centroid and the
  // points of its visible outline move along it. Without the two rules for objects cut by the
  // scan's edge (MotionSupport's and the tracker's), the 0.25 m pillar 1.8 m away was MOVING in 7
  // scans at 1 rad/s; either rule alone prevents it here.
  for (double turn_rate : {0.3, 0.6, 1.0})
    for (double radius : {0.1, 0.25})
      for (double distance : {1.2, 1.8, 2.4})
        EXPECT_EQ(scansWithAPillarComingIntoViewMoving(turn_rate, radius, distance), 0)
            << turn_rate << " rad/s, radius " << radius << " m, " << distance << " m away";
}

// A mount post of the robot, 0.13 m from the scanner, drives along with it: in the fixed frame it
// moves at the robot's speed. Counts the scans with a MOVING object within 0.3 m of the sensor,
// and checks that the odometry holds.
int scansWithTheRobotsOwnPostMoving(double min_range) {
  SyntheticScanner scanner;
  PerceptionParams perception_params;
  perception_params.min_range = min_range;
  ScanPerception perception(perception_params);
  MotionDetector detector;
  const Scenario driving{true, false};
  const Pose2 odom_origin = robotAt(driving, 0.0);
  const Eigen::Vector2d post_in_sensor(0.08, 0.1);
  int moving_scans = 0;
  for (int scan = 0; scan <= 80; ++scan) {
    const double t = scan / kRate;
    const Pose2 sensor = robotAt(driving, t);
    std::vector<Shape> world = furnishedRoom();
    world.push_back(Shape::circle(sensor.transform(post_in_sensor), 0.02));
    scanner.seed = static_cast<unsigned>(scan + 1);
    const DetectionResult& result =
        detector.process(perception.process(ScanView(scanner.scan(seenFrom(world, sensor)), scanner.geometry)), t);
    EXPECT_FALSE(isFallback(result.odometry.status)) << "at " << t << " s";
    const Pose2 odometry_error = (odom_origin.inverse() * sensor).inverse() * result.odometry.pose;
    EXPECT_LT(odometry_error.distance(), 0.03) << "at " << t << " s";
    bool post_moving = false;
    for (const TrackedObject& object : result.objects) {
      const double range = result.odometry.pose.inverse().transform(object.position).norm();
      post_moving |= range < 0.3 && object.state == ObstacleState::Moving;
    }
    moving_scans += post_moving;
  }
  return moving_scans;
}

TEST(MotionDetector, TheRobotsOwnBodyNearerThanMinRangeIsNoObstacle) {
  EXPECT_GT(scansWithTheRobotsOwnPostMoving(0.0), 20);  // the robot's own post, MOVING
  EXPECT_EQ(scansWithTheRobotsOwnPostMoving(0.2), 0);
}

}  // namespace
}  // namespace laser_moving_obstacles
