#include "laser_moving_obstacles/core/simplification_error.h"

#include <cmath>

namespace laser_moving_obstacles {

double distanceToLine(const Point2& p, const Point2& a, const Point2& b) {
  const Eigen::Vector2d direction = (b - a).cast<double>();
  const Eigen::Vector2d offset = (p - a).cast<double>();
  const double length = direction.norm();
  if (length <= 0.0) return offset.norm();
  return std::fabs(direction.x() * offset.y() - direction.y() * offset.x()) / length;
}

// Eq. 17 sums, for each leg between consecutive polyline vertices k and m, the squared distances
// of the reference points from the leg's line (eq. 18). Over a whole object every beam counts
// once: a leg takes the beams from its first vertex up to (not including) the next one, and the
// last leg also takes the last vertex.
void SimplificationError::addObject(const std::vector<Point2>& reference_points,
                                    const std::vector<Point2>& measured_points,
                                    const std::uint32_t* polyline_beams, std::size_t polyline_size,
                                    const std::uint32_t* object_beams, std::size_t object_size) {
  if (polyline_size == 0 || object_size == 0) return;
  std::size_t leg = 0;  // the leg runs from polyline_beams[leg] to polyline_beams[leg + 1]
  for (std::size_t i = 0; i < object_size; ++i) {
    const std::uint32_t beam = object_beams[i];
    while (leg + 2 < polyline_size && beam >= polyline_beams[leg + 1]) ++leg;
    const Point2& reference = reference_points[beam];
    if (!reference.allFinite()) continue;
    const Point2& a = measured_points[polyline_beams[leg]];
    const Point2& b = measured_points[polyline_beams[std::min(leg + 1, polyline_size - 1)]];
    const double distance = distanceToLine(reference, a, b);
    sum_squares_ += distance * distance;
    ++count_;
  }
}

double SimplificationError::rmse() const {
  return count_ == 0 ? 0.0 : std::sqrt(sum_squares_ / static_cast<double>(count_));
}

}  // namespace laser_moving_obstacles
