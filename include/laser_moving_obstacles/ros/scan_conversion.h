#pragma once

#include <sensor_msgs/LaserScan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {

/// How the beams of a LaserScan are read into the core's frame, where they run counter-clockwise
/// (angle_increment > 0) about an upward z axis.
struct ScanOrientation {
  /// The scanner is mounted upside down (its z axis points down in base_frame): the core works in
  /// its frame turned upright (roll pi), where every angle is negated.
  bool upside_down = false;
  /// Beams are read last to first: angle_increment is negative, in that upright frame.
  bool reversed = false;

  /// Beam of the message for beam `beam` of the core's scan of `count` beams.
  std::uint32_t messageBeam(std::uint32_t beam, std::size_t count) const {
    return reversed ? static_cast<std::uint32_t>(count - 1 - beam) : beam;
  }
};

/// The orientation of `scan` from a scanner that is upside down or not.
ScanOrientation orientationOf(const sensor_msgs::LaserScan& scan, bool upside_down);

/// The scan's angles in the core's frame (what orientationOf() says).
ScanGeometry uprightGeometry(const sensor_msgs::LaserScan& scan, const ScanOrientation& orientation);

/// The scan in the core's frame: a view over msg.ranges (no copy) when the beams keep their order,
/// else over `reversed_ranges`, filled here. Valid while the message and that buffer live.
ScanView viewOf(const sensor_msgs::LaserScan& scan, const ScanOrientation& orientation,
                std::vector<float>& reversed_ranges);

/// A frame id without the leading slash that tf2 rejects ("/laser" -> "laser").
std::string withoutLeadingSlash(const std::string& frame_id);

/// Why a LaserScan cannot be processed, or an empty string. Checks what describeScanProblem()
/// checks, plus no beams at all and an empty frame_id.
std::string describeLaserScanProblem(const sensor_msgs::LaserScan& scan);

/// Beams the angle fields announce: (angle_max - angle_min) / angle_increment + 1 (either sign of
/// angle_increment), or -1 when they announce no whole number of beams.
long announcedBeamCount(const sensor_msgs::LaserScan& scan);

}  // namespace laser_moving_obstacles
