#pragma once

namespace laser_moving_obstacles {

/// Standard deviation of a range, piecewise linear between two published figures. Defaults:
/// Hokuyo UTM-30LX datasheet, sigma < 10 mm up to 10 m and < 30 mm up to 30 m.
struct RangeNoiseModel {
  double sigma_near = 0.010;  ///< m, sigma at and below near_range
  double near_range = 10.0;   ///< m
  double sigma_far = 0.030;   ///< m, sigma at and beyond far_range
  double far_range = 30.0;    ///< m

  /// m, sigma of a range of r metres.
  double sigma(double r) const {
    if (r <= near_range || far_range <= near_range) return sigma_near;
    if (r >= far_range) return sigma_far;
    return sigma_near + (sigma_far - sigma_near) * (r - near_range) / (far_range - near_range);
  }
};

}  // namespace laser_moving_obstacles
