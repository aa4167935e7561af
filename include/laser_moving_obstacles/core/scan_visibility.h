#pragma once

#include <Eigen/Core>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// What one scan saw of the plane around the sensor: that something expected at a place is not there.
class ScanVisibility {
 public:
  /// `features` (kept by reference) of the scan taken from `sensor_pose` in the fixed frame.
  ScanVisibility(const ScanFeatures& features, const Pose2& sensor_pose)
      : features_(features), sensor_from_fixed_(sensor_pose.inverse()) {}

  /// Whether the scan saw the disc of `radius` (m) around `place` (fixed frame) empty: within the
  /// field of view, every beam across it returned beyond it, or nothing up to range_max.
  bool seesFree(const Eigen::Vector2d& place, double radius) const;

 private:
  const ScanFeatures& features_;
  Pose2 sensor_from_fixed_;
};

}  // namespace laser_moving_obstacles
