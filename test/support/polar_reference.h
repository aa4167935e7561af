#pragma once

#include <cmath>
#include <vector>

#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {
namespace testing_support {

/// The benchmarks' reference: a scan's ranges to Cartesian points by the beams' directions worked
/// out beforehand, the least any consumer of a scan does. Benchmark times are quoted as ratios to
/// it, so that the machine's speed of the day divides out.
class PolarReference {
 public:
  PolarReference(const ScanGeometry& geometry, std::size_t beams) : directions_(beams), points_(beams) {
    const std::vector<float> unit(beams, 1.f);
    const ScanView scan(unit, geometry);
    for (std::size_t beam = 0; beam < beams; ++beam)
      directions_[beam] = Point2(std::cos(scan.angle(beam)), std::sin(scan.angle(beam)));
  }

  /// The points of `ranges` (as many as the beams).
  const std::vector<Point2>& convert(const std::vector<float>& ranges) {
    for (std::size_t beam = 0; beam < directions_.size(); ++beam) points_[beam] = directions_[beam] * ranges[beam];
    return points_;
  }

 private:
  std::vector<Point2> directions_;
  std::vector<Point2> points_;
};

}  // namespace testing_support
}  // namespace laser_moving_obstacles
