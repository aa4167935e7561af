#include "laser_moving_obstacles/core/scan_visibility.h"

#include <cmath>

namespace laser_moving_obstacles {

bool ScanVisibility::seesFree(const Eigen::Vector2d& place, double radius) const {
  const ScanGeometry& geometry = features_.geometry;
  const std::size_t beams = features_.points.size();
  if (beams == 0 || !(geometry.angle_increment > 0.f)) return false;
  const Eigen::Vector2d in_sensor = sensor_from_fixed_.transform(place);
  const double range = in_sensor.norm();
  if (!(range > radius)) return false;
  const double far_edge = range + radius;
  const double bearing = std::atan2(in_sensor.y(), in_sensor.x());
  const double half_width = std::asin(radius / range);
  const double first = std::ceil((bearing - half_width - geometry.angle_min) / geometry.angle_increment);
  const double last = std::floor((bearing + half_width - geometry.angle_min) / geometry.angle_increment);
  if (first < 0.0 || last > static_cast<double>(beams - 1) || last < first) return false;
  for (std::size_t beam = static_cast<std::size_t>(first); beam <= static_cast<std::size_t>(last); ++beam) {
    const float beam_range = features_.beamRange(beam);
    // Stopped at the disc or in front of it, or told nothing (NaN fails the test).
    if (!(beam_range >= far_edge)) return false;
    if (std::isinf(beam_range) && far_edge >= geometry.range_max) return false;  // no return, too far to tell
  }
  return true;
}

}  // namespace laser_moving_obstacles
