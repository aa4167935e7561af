#pragma once

#include <cmath>

#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// m, distance of point p from the line through a and b (eq. 18's line in a form that also holds
/// for vertical lines; the paper's slope form divides by x_m - x_k); from a when a == b.
inline double distanceToLine(const Point2& p, const Point2& a, const Point2& b) {
  const Eigen::Vector2d direction = (b - a).cast<double>();
  const Eigen::Vector2d offset = (p - a).cast<double>();
  const double length = direction.norm();
  if (length <= 0.0) return offset.norm();
  return std::fabs(direction.x() * offset.y() - direction.y() * offset.x()) / length;
}

}  // namespace laser_moving_obstacles
