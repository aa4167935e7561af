#pragma once

// Scans ray-cast from known geometry, for the core's tests.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {
namespace testing_support {

inline double degrees(double value) { return value * M_PI / 180.0; }

/// A line segment or a circle that beams can hit.
struct Shape {
  enum Kind { Segment, Circle } kind;
  Eigen::Vector2d a, b;  // segment ends, or (centre, unused) for a circle
  double radius = 0.0;

  static Shape segment(Eigen::Vector2d from, Eigen::Vector2d to) { return {Segment, from, to, 0.0}; }
  static Shape circle(Eigen::Vector2d centre, double radius) {
    return {Circle, centre, Eigen::Vector2d::Zero(), radius};
  }

  /// Distance along the unit ray from the origin at which it hits the shape, or +inf.
  double intersect(const Eigen::Vector2d& direction) const {
    const double none = std::numeric_limits<double>::infinity();
    if (kind == Segment) {
      const Eigen::Vector2d edge = b - a;
      const double denominator = direction.x() * edge.y() - direction.y() * edge.x();
      if (std::fabs(denominator) < 1e-12) return none;
      const double t = (a.x() * edge.y() - a.y() * edge.x()) / denominator;
      const double s = (a.x() * direction.y() - a.y() * direction.x()) / denominator;
      return (t > 0.0 && s >= 0.0 && s <= 1.0) ? t : none;
    }
    const double along = direction.dot(a);
    const double discriminant = along * along - (a.squaredNorm() - radius * radius);
    if (discriminant < 0.0) return none;
    const double t = along - std::sqrt(discriminant);
    return t > 0.0 ? t : none;
  }
};

/// A scanner at the origin of its frame; defaults are a Hokuyo UTM-30LX.
struct SyntheticScanner {
  ScanGeometry geometry{static_cast<float>(degrees(-135.0)), static_cast<float>(degrees(0.25)), 0.1f,
                        30.0f};
  std::size_t beams = 1081;
  double noise_sigma = 0.0;  // m
  unsigned seed = 1;

  double angle(std::size_t beam) const { return geometry.angle_min + beam * static_cast<double>(geometry.angle_increment); }

  /// Ranges of the nearest hit per beam (+inf for none), with Gaussian noise.
  std::vector<float> scan(const std::vector<Shape>& shapes) const {
    std::mt19937 generator(seed);
    std::normal_distribution<double> noise(0.0, noise_sigma > 0.0 ? noise_sigma : 1.0);  // drawn even without noise, so beams keep their samples
    std::vector<float> ranges(beams);
    for (std::size_t beam = 0; beam < beams; ++beam) {
      const Eigen::Vector2d direction(std::cos(angle(beam)), std::sin(angle(beam)));
      double nearest = std::numeric_limits<double>::infinity();
      for (const Shape& shape : shapes) nearest = std::min(nearest, shape.intersect(direction));
      const double sample = noise(generator);
      if (std::isfinite(nearest) && noise_sigma > 0.0) nearest += sample;
      ranges[beam] = static_cast<float>(nearest);
    }
    return ranges;
  }

  /// The beam nearest to a direction.
  std::size_t beamAt(double angle_rad) const {
    return static_cast<std::size_t>(std::lround((angle_rad - geometry.angle_min) / geometry.angle_increment));
  }
};

}  // namespace testing_support
}  // namespace laser_moving_obstacles
