#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// Accumulates the paper's RMSE (eqs. 17-18): the distance of reference points (the noise-free
/// ranges) from the line through the polyline vertices that bracket them.
class SimplificationError {
 public:
  /// Adds one object: the squared distances of its reference points (the noise-free ranges,
  /// one point per beam, NaN where there is none) from the legs of its polyline, whose vertices
  /// are taken from the measured points. `polyline_beams` and `object_beams` are in scan order.
  void addObject(const std::vector<Point2>& reference_points,
                 const std::vector<Point2>& measured_points, const std::uint32_t* polyline_beams,
                 std::size_t polyline_size, const std::uint32_t* object_beams,
                 std::size_t object_size);
  double rmse() const;
  std::size_t count() const { return count_; }

 private:
  double sum_squares_ = 0.0;
  std::size_t count_ = 0;
};

/// m, distance of point p from the line through a and b (eq. 18's line written in a form that is
/// also valid for vertical lines; the paper's slope form divides by x_m - x_k).
double distanceToLine(const Point2& p, const Point2& a, const Point2& b);

}  // namespace laser_moving_obstacles
