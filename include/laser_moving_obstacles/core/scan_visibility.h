#pragma once

#include <Eigen/Core>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// What one scan saw of the plane around the sensor: negative information, to tell that
/// something expected at a place is not there.
class ScanVisibility {
 public:
  /// `features` of the scan (kept by reference: valid while they are) taken from `sensor_pose`
  /// in the fixed frame.
  ScanVisibility(const ScanFeatures& features, const Pose2& sensor_pose)
      : features_(features), sensor_from_fixed_(sensor_pose.inverse()) {}

  /// Whether the scan saw the disc of `radius` (m) around `place` (fixed frame) empty: the disc
  /// lies in the field of view, and every beam across it passed beyond its far edge (a return
  /// farther away, or no return up to range_max). A beam that stopped at the disc or in front of
  /// it, an invalid beam, or a disc reaching past the field of view or around the sensor: not seen
  /// free.
  bool seesFree(const Eigen::Vector2d& place, double radius) const;

 private:
  const ScanFeatures& features_;
  Pose2 sensor_from_fixed_;
};

}  // namespace laser_moving_obstacles
