#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/motion_classification.h"
#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// m/s, the drift of a shadow edge the sensor's own motion may cause for an apparent point still
/// to support motion: half of the speed that keeps an object MOVING, so that it cannot make
/// anything MOVING.
inline double maxShadowSpeed(const MotionClassificationParams& rules) {
  return 0.5 * holdingSpeed(rules);
}

/// Which significant points can show that their object moves. A real point is where its object
/// ends. An apparent point is where an occluder's edge cuts the object off, and it slides with
/// that edge when the occluder moves or the sensor travels: the shadow a passing person casts on
/// a wall would be MOVING. When neither does (the sensor may turn about itself), the cut stays
/// where it is and an apparent end moves only as its object does (a leg walking out from behind a
/// chair leg, seen by a standing robot): it then supports motion as a real point does. Its
/// displacement is still the projection of eqs. 12-14; only its support changes. No point of an
/// object cut by an edge of the scan (one that takes its first or last beam) supports motion: the
/// object is seen in part, and a turning sensor shows more or less of it.
class MotionSupport {
 public:
  /// Per significant point of `current` (scan at `stamp`, s, from the sensor at `sensor_pose` in
  /// the fixed frame), 1 when it supports motion: real, or hidden by an occluder whose edge stood
  /// between the same two beams, at the same range within the noise, in the previous scan (beams
  /// compared where they look the same way, the sensor's turn since taken out), while the
  /// sensor's translation over the last `still_window` s moved its shadow at the point's range
  /// slower than `max_shadow_speed` (m/s). A translation t moves the shadow that an edge at range
  /// r_o casts at range r by t (r - r_o) / r_o; the scanner turning about itself moves none. (The
  /// odometry of single scans jitters by millimetres: the sensor's motion is judged over the
  /// window.) Without a previous scan of the same size, only real points support motion; on an
  /// object cut by an edge of the scan, none does.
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
