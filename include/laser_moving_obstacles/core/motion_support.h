#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/motion_classification.h"
#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// m/s, the most drift of a shadow edge, from the sensor's motion, that lets an apparent point
/// support motion: half the holding speed, so that it cannot make anything MOVING.
inline double maxShadowSpeed(const MotionClassificationParams& rules) {
  return 0.5 * holdingSpeed(rules);
}

/// Which significant points can show that their object moves: real points, and apparent points
/// whose occluder's edge and shadow stand still (docs/decisions/0010); none of an object cut by an
/// edge of the scan. Displacements are unchanged (eqs. 12-14); only their support is.
class MotionSupport {
 public:
  /// Per significant point of `current` (at `stamp`, s, sensor at `sensor_pose`), 1 when it supports
  /// motion: real, or behind an occluder's edge that stood there in the previous scan (of the same
  /// size) while the sensor's travel over `still_window` s drifted its shadow below `max_shadow_speed`.
  const std::vector<std::uint8_t>& update(const ScanFeatures& current, double stamp,
                                          const Pose2& sensor_pose, double still_window,
                                          double max_shadow_speed, const RangeNoiseModel& noise);
  /// The same for the previous scan's significant points (as update() marked them then).
  const std::vector<std::uint8_t>& previous() const { return previous_; }
  const std::vector<std::uint8_t>& current() const { return current_; }
  /// Forgets the previous scan.
  void reset();

 private:
  struct StampedPose {
    double stamp;
    Pose2 pose;
  };
  std::vector<StampedPose> poses_;      ///< the sensor's, over the last still_window, oldest first
  std::vector<Point2> previous_beams_;  ///< the previous scan's points, one per beam
  std::vector<std::uint8_t> current_;
  std::vector<std::uint8_t> previous_;
};

}  // namespace laser_moving_obstacles
