#include "laser_moving_obstacles/core/scan_perception.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace laser_moving_obstacles {

void ScanPerception::updateBeamDirections(const ScanView& scan) {
  const ScanGeometry& geometry = scan.geometry();
  if (beam_directions_.size() == scan.size() &&
      directions_geometry_.angle_min == geometry.angle_min &&
      directions_geometry_.angle_increment == geometry.angle_increment) {
    return;
  }
  beam_directions_.resize(scan.size());
  for (std::size_t beam = 0; beam < scan.size(); ++beam) {
    const double angle = scan.angle(beam);
    beam_directions_[beam] = Point2(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
  }
  directions_geometry_ = geometry;
}

void ScanPerception::computePoints(const ScanView& scan) {
  const float not_a_point = std::numeric_limits<float>::quiet_NaN();
  features_.points.resize(scan.size());
  features_.beam_status.resize(scan.size());
  for (std::size_t beam = 0; beam < scan.size(); ++beam) {
    const BeamStatus status = scan.status(beam);
    features_.beam_status[beam] = status;
    features_.points[beam] = status == BeamStatus::Valid ? Point2(beam_directions_[beam] * scan.range(beam))
                                                         : Point2(not_a_point, not_a_point);
  }
}

ScanView ScanPerception::withoutBody(const ScanView& scan) {
  if (body_ranges_.size() != scan.size()) return scan;
  masked_ranges_.assign(scan.data(), scan.data() + scan.size());
  for (std::size_t beam = 0; beam < scan.size(); ++beam) {
    if (body_ranges_[beam] > 0.f && masked_ranges_[beam] <= body_ranges_[beam]) masked_ranges_[beam] = -std::numeric_limits<float>::infinity();
  }
  return ScanView(masked_ranges_.data(), masked_ranges_.size(), scan.geometry());
}

const ScanFeatures& ScanPerception::process(const ScanView& input) {
  features_.clear();
  features_.geometry = input.geometry();
  if (!describeScanProblem(input.geometry(), input.size()).empty()) return features_;
  // Returns from the robot itself read as too close.
  features_.geometry.range_min = std::max(features_.geometry.range_min, static_cast<float>(params_.min_range));
  const ScanView scan = withoutBody(ScanView(input.data(), input.size(), features_.geometry));
  updateBeamDirections(scan);
  computePoints(scan);
  segmenter_.segment(scan, params_.segmentation, params_.noise, features_);
  simplifyObjects(params_.simplification, features_);
  significant_point_finder_.find(scan, params_.significant_points, params_.noise, features_);
  return features_;
}

}  // namespace laser_moving_obstacles
