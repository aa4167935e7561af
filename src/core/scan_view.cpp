#include "laser_moving_obstacles/core/scan_view.h"

#include <sstream>

namespace laser_moving_obstacles {

std::string describeScanProblem(const ScanGeometry& geometry, std::size_t beam_count) {
  const bool angles_finite = std::isfinite(geometry.angle_min) && std::isfinite(geometry.angle_increment);
  const bool increment_positive = angles_finite && geometry.angle_increment > 0.f;
  const bool ranges_valid = std::isfinite(geometry.range_min) && std::isfinite(geometry.range_max) &&
                            geometry.range_min >= 0.f && geometry.range_max > geometry.range_min;
  const bool within_a_turn =
      beam_count == 0 || !increment_positive ||
      static_cast<double>(geometry.angle_increment) * static_cast<double>(beam_count - 1) <=
          2.0 * M_PI + 1e-3;
  if (angles_finite && increment_positive && ranges_valid && within_a_turn) return std::string();

  std::ostringstream problem;
  if (!angles_finite) {
    problem << "angle_min or angle_increment is not finite";
  } else if (!increment_positive) {
    problem << "angle_increment is " << geometry.angle_increment << " rad; it must be positive";
  } else if (!ranges_valid) {
    problem << "range limits [" << geometry.range_min << ", " << geometry.range_max
            << "] m are not a valid interval";
  } else {
    problem << beam_count << " beams of " << geometry.angle_increment
            << " rad span more than a full turn";
  }
  return problem.str();
}

}  // namespace laser_moving_obstacles
