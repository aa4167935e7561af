#pragma once

// Hand-made ScanFeatures for the tests of matching, displacement and tracking: objects given by
// their significant points in a fixed frame, seen from a sensor pose.

#include <Eigen/Core>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {
namespace testing_support {

/// A significant point of a hand-made object, in the fixed frame.
struct WorldPoint {
  Eigen::Vector2d position;
  bool apparent = false;
};

/// An object: its significant points in scan order (the first is its first outline point, the last
/// its last outline point, the others inner corners).
using WorldObject = std::vector<WorldPoint>;

inline WorldObject realObject(const std::vector<Eigen::Vector2d>& positions) {
  WorldObject object;
  for (const Eigen::Vector2d& p : positions) object.push_back(WorldPoint{p, false});
  return object;
}

inline WorldObject translated(WorldObject object, const Eigen::Vector2d& offset) {
  for (WorldPoint& point : object) point.position += offset;
  return object;
}

/// The features of a scan taken from `sensor_pose` (pose of the sensor in the fixed frame). Beam
/// numbers increase through the objects in the given order; points stays empty.
inline ScanFeatures makeFeatures(const std::vector<WorldObject>& objects,
                                 const Pose2& sensor_pose = Pose2()) {
  ScanFeatures features;
  const Pose2 world_in_sensor = sensor_pose.inverse();
  std::uint32_t beam = 0;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    ScanObject object;
    object.significant_points.begin = static_cast<std::uint32_t>(features.significant_points.size());
    for (std::size_t i = 0; i < objects[k].size(); ++i) {
      SignificantPoint point;
      point.position = world_in_sensor.transform(objects[k][i].position).cast<float>();
      point.beam = beam;
      beam += 10;
      point.object = static_cast<std::uint32_t>(k);
      point.apparent = objects[k][i].apparent;
      point.kind = i == 0 ? SignificantPointKind::FirstOutline
                          : (i + 1 == objects[k].size() ? SignificantPointKind::LastOutline
                                                        : SignificantPointKind::InnerCorner);
      features.significant_points.push_back(point);
    }
    object.significant_points.end = static_cast<std::uint32_t>(features.significant_points.size());
    features.objects.push_back(object);
    beam += 20;
  }
  return features;
}

}  // namespace testing_support
}  // namespace laser_moving_obstacles
