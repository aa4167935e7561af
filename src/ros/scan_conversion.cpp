#include "laser_moving_obstacles/ros/scan_conversion.h"

#include <cmath>

namespace laser_moving_obstacles {

std::string withoutLeadingSlash(const std::string& frame_id) {
  const std::size_t first = frame_id.find_first_not_of('/');
  return first == std::string::npos ? std::string() : frame_id.substr(first);
}

std::string describeLaserScanProblem(const sensor_msgs::LaserScan& scan) {
  // An empty scan carries neither points nor a geometry to check: processing it would only make
  // the odometry fall back.
  if (scan.ranges.empty()) return "the scan has no beams";
  const std::string problem = describeScanProblem(viewOf(scan).geometry(), scan.ranges.size());
  if (!problem.empty()) return problem;
  if (withoutLeadingSlash(scan.header.frame_id).empty()) return "header.frame_id is empty";
  return std::string();
}

long announcedBeamCount(const sensor_msgs::LaserScan& scan) {
  if (!(scan.angle_increment > 0.f)) return -1;
  const double steps = (static_cast<double>(scan.angle_max) - scan.angle_min) / scan.angle_increment;
  if (!std::isfinite(steps) || steps < -0.5) return -1;
  return std::lround(steps) + 1;
}

}  // namespace laser_moving_obstacles
