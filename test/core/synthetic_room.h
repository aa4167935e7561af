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

}  // namespace testing_support
}  // namespace laser_moving_obstacles
