#pragma once

#include <sensor_msgs/LaserScan.h>

#include <string>

#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {

/// A view over msg.ranges (no copy); valid while the message lives.
inline ScanView viewOf(const sensor_msgs::LaserScan& scan) {
  return ScanView(scan.ranges.data(), scan.ranges.size(),
                  ScanGeometry{scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max});
}

/// A frame id without the leading slash that tf2 rejects ("/laser" -> "laser").
std::string withoutLeadingSlash(const std::string& frame_id);

/// Why a LaserScan cannot be processed, or an empty string. Checks what describeScanProblem()
/// checks, plus no beams at all and an empty frame_id.
std::string describeLaserScanProblem(const sensor_msgs::LaserScan& scan);

/// Beams the angle fields announce: (angle_max - angle_min) / angle_increment + 1, or -1 when
/// they announce no whole number of beams.
long announcedBeamCount(const sensor_msgs::LaserScan& scan);

}  // namespace laser_moving_obstacles
