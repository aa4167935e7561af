#include "laser_moving_obstacles/ros/scan_conversion.h"

#include <cmath>

namespace laser_moving_obstacles {

std::string withoutLeadingSlash(const std::string& frame_id) {
  const std::size_t first = frame_id.find_first_not_of('/');
  return first == std::string::npos ? std::string() : frame_id.substr(first);
}

ScanOrientation orientationOf(const sensor_msgs::LaserScan& scan, bool upside_down) {
  ScanOrientation orientation;
  orientation.upside_down = upside_down;
  // Upside down, the angles change sign, and so does the direction the beams turn.
  orientation.reversed = upside_down ? scan.angle_increment > 0.f : scan.angle_increment < 0.f;
  return orientation;
}

ScanGeometry uprightGeometry(const sensor_msgs::LaserScan& scan, const ScanOrientation& orientation) {
  const float sign = orientation.upside_down ? -1.f : 1.f;
  const float last = scan.ranges.empty() ? 0.f : static_cast<float>(scan.ranges.size() - 1);
  ScanGeometry geometry{sign * scan.angle_min, sign * scan.angle_increment, scan.range_min, scan.range_max};
  if (orientation.reversed) {
    // Beam k of the core is beam count - 1 - k of the message.
    geometry.angle_min = sign * (scan.angle_min + last * scan.angle_increment);
    geometry.angle_increment = -geometry.angle_increment;
  }
  return geometry;
}

ScanView viewOf(const sensor_msgs::LaserScan& scan, const ScanOrientation& orientation,
                std::vector<float>& reversed_ranges) {
  const ScanGeometry geometry = uprightGeometry(scan, orientation);
  if (!orientation.reversed) return ScanView(scan.ranges.data(), scan.ranges.size(), geometry);
  reversed_ranges.assign(scan.ranges.rbegin(), scan.ranges.rend());
  return ScanView(reversed_ranges.data(), reversed_ranges.size(), geometry);
}

std::string describeLaserScanProblem(const sensor_msgs::LaserScan& scan) {
  // An empty scan carries neither points nor a geometry to check: processing it would only make
  // the odometry fall back.
  if (scan.ranges.empty()) return "the scan has no beams";
  if (scan.angle_increment == 0.f) return "angle_increment is 0 rad: the beams have no directions";
  const std::string problem =
      describeScanProblem(uprightGeometry(scan, orientationOf(scan, false)), scan.ranges.size());
  if (!problem.empty()) return problem;
  if (withoutLeadingSlash(scan.header.frame_id).empty()) return "header.frame_id is empty";
  return std::string();
}

long announcedBeamCount(const sensor_msgs::LaserScan& scan) {
  if (!(scan.angle_increment != 0.f)) return -1;
  const double steps = (static_cast<double>(scan.angle_max) - scan.angle_min) / scan.angle_increment;
  if (!std::isfinite(steps) || steps < -0.5) return -1;
  return std::lround(steps) + 1;
}

}  // namespace laser_moving_obstacles
