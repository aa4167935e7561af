#pragma once

// A known room scanned from known poses, for the odometry and detector tests.

#include <cmath>
#include <limits>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "synthetic_scan.h"

namespace laser_moving_obstacles {
namespace testing_support {

/// The shapes of a world (fixed frame) in the frame of a sensor at `sensor_pose`.
inline std::vector<Shape> seenFrom(const std::vector<Shape>& world, const Pose2& sensor_pose) {
  const Pose2 world_in_sensor = sensor_pose.inverse();
  std::vector<Shape> shapes;
  for (const Shape& shape : world) {
    Shape moved = shape;
    moved.a = world_in_sensor.transform(shape.a);
    if (shape.kind == Shape::Segment) moved.b = world_in_sensor.transform(shape.b);
    shapes.push_back(moved);
  }
  return shapes;
}

/// An 8 m x 6 m room with a pillar and two boxes, so that no direction is free.
inline std::vector<Shape> furnishedRoom() {
  using V = Eigen::Vector2d;
  std::vector<Shape> room = {
      Shape::segment(V(-4, -3), V(4, -3)), Shape::segment(V(4, -3), V(4, 3)),
      Shape::segment(V(4, 3), V(-4, 3)),   Shape::segment(V(-4, 3), V(-4, -3)),
      Shape::circle(V(1.5, 1.2), 0.2),
      Shape::segment(V(-2.0, -1.5), V(-1.4, -1.5)), Shape::segment(V(-1.4, -1.5), V(-1.4, -0.9)),
      Shape::segment(V(2.2, -2.0), V(2.8, -1.6)),
  };
  return room;
}

/// A corridor 2 m wide and far longer than the range: nothing fixes the position along it.
inline std::vector<Shape> longCorridor() {
  using V = Eigen::Vector2d;
  return {Shape::segment(V(-100, -1), V(100, -1)), Shape::segment(V(-100, 1), V(100, 1))};
}

/// Points of a scan in the sensor frame, NaN where the beam has no valid return.
inline std::vector<Point2> scanPoints(const SyntheticScanner& scanner, const std::vector<float>& ranges) {
  std::vector<Point2> points(ranges.size());
  const float none = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t beam = 0; beam < ranges.size(); ++beam) {
    const float r = ranges[beam];
    const bool valid = std::isfinite(r) && r >= scanner.geometry.range_min && r < scanner.geometry.range_max;
    const double angle = scanner.angle(beam);
    points[beam] = valid ? Point2(static_cast<float>(r * std::cos(angle)), static_cast<float>(r * std::sin(angle)))
                         : Point2(none, none);
  }
  return points;
}

inline std::vector<Point2> scanPointsFrom(const SyntheticScanner& scanner, const std::vector<Shape>& world,
                                         const Pose2& sensor_pose) {
  return scanPoints(scanner, scanner.scan(seenFrom(world, sensor_pose)));
}

/// The world and the sensor's pose at one instant.
struct SceneAtTime {
  std::vector<Shape> shapes;  ///< fixed frame
  Pose2 sensor_pose;
};

/// A furnished 10 m x 8 m office with pillars and boxes, a robot driving back and forth at
/// 0.5 m/s while swaying, and two people (0.15 m circles) crossing at 1 m/s; `t` in seconds.
inline SceneAtTime officeWithWalkers(double t) {
  using V = Eigen::Vector2d;
  SceneAtTime scene;
  scene.shapes = {Shape::segment(V(-5, -4), V(5, -4)),   Shape::segment(V(5, -4), V(5, 4)),
                  Shape::segment(V(5, 4), V(-5, 4)),     Shape::segment(V(-5, 4), V(-5, -4)),
                  Shape::segment(V(-2, -2), V(-1.2, -2)), Shape::segment(V(-1.2, -2), V(-1.2, -1.4)),
                  Shape::segment(V(2, 1), V(3, 1.5)),     Shape::segment(V(3, 1.5), V(2.8, 2.2)),
                  Shape::circle(V(1, 2.5), 0.2),          Shape::circle(V(-3, 2), 0.15),
                  Shape::circle(V(3.5, -2.5), 0.25),
                  Shape::circle(V(-1.0 + std::fmod(t, 4.0), -3.0), 0.15),
                  Shape::circle(V(0.5, 3.0 - std::fmod(t, 5.0)), 0.15)};
  const double phase = std::fmod(t, 8.0);
  scene.sensor_pose = Pose2(-3.0 + 0.5 * std::min(phase, 8.0 - phase), 0.0, 0.05 * std::sin(t));
  return scene;
}

/// Ranges of the office at time `t` as a UTM-30LX-like scanner with `noise_sigma` sees them.
inline std::vector<float> officeScan(double t, double noise_sigma, unsigned seed) {
  SyntheticScanner scanner;
  scanner.noise_sigma = noise_sigma;
  scanner.seed = seed;
  const SceneAtTime scene = officeWithWalkers(t);
  return scanner.scan(seenFrom(scene.shapes, scene.sensor_pose));
}

}  // namespace testing_support
}  // namespace laser_moving_obstacles
