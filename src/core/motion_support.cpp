#include "laser_moving_obstacles/core/motion_support.h"

#include <algorithm>
#include <cmath>

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

void MotionSupport::reset() {
  poses_.clear();
  previous_beams_.clear();
  current_.clear();
  previous_.clear();
}

const std::vector<std::uint8_t>& MotionSupport::update(const ScanFeatures& current, double stamp,
                                                       const Pose2& sensor_pose, double still_window,
                                                       double max_shadow_speed,
                                                       const RangeNoiseModel& noise) {
  previous_.swap(current_);
  const std::vector<SignificantPoint>& points = current.significant_points;
  current_.resize(points.size());
  if (!poses_.empty() && stamp < poses_.back().stamp) poses_.clear();
  std::size_t expired = 0;
  while (expired + 1 < poses_.size() && reaches(stamp - poses_[expired + 1].stamp, still_window)) ++expired;
  poses_.erase(poses_.begin(), poses_.begin() + static_cast<long>(expired));
  // The sensor's motion over the last still_window at least: until the history is that long,
  // nothing tells a still sensor from a slow one.
  const double span = poses_.empty() ? 0.0 : stamp - poses_.front().stamp;
  const bool comparable =
      span > 0.0 && reaches(span, still_window) && previous_beams_.size() == current.points.size();
  const Pose2 motion = comparable ? poses_.front().pose.inverse() * sensor_pose : Pose2();
  const double translation = std::hypot(motion.x, motion.y);
  // The previous scan's beam that looked the way a current beam looks: the sensor turned since.
  long beam_shift = 0;
  if (comparable && current.geometry.angle_increment > 0.f) {
    const double shift = (poses_.back().pose.inverse() * sensor_pose).yaw / current.geometry.angle_increment;
    // Turned by more than the scan holds (beams a hair apart): no previous beam looked that way.
    const double beyond = static_cast<double>(previous_beams_.size()) + 1.0;
    beam_shift = std::fabs(shift) < beyond ? std::lround(shift) : static_cast<long>(beyond);
  }
  const auto previous_beam = [&](std::uint32_t beam) -> const Point2* {
    const long before = static_cast<long>(beam) + beam_shift;
    if (before < 0 || before >= static_cast<long>(previous_beams_.size())) return nullptr;
    return &previous_beams_[static_cast<std::size_t>(before)];
  };
  for (std::size_t k = 0; k < points.size(); ++k) {
    const SignificantPoint& point = points[k];
    current_[k] = !point.apparent;
    if (!point.apparent || !comparable || point.occluder_beam >= current.points.size()) continue;
    const Point2& occluder_now = current.points[point.occluder_beam];
    if (!occluder_now.allFinite()) continue;
    // The sensor's own motion moves the shadow that an edge at range r_o casts at range r: a
    // translation t by t (r - r_o) / r_o, turning about the scanner not at all.
    const double occluder_range = occluder_now.norm();
    const double range = point.position.norm();
    if (translation * std::max(0.0, range - occluder_range) > max_shadow_speed * span * occluder_range) continue;
    const Point2* occluder_before = previous_beam(point.occluder_beam);
    if (occluder_before == nullptr || !occluder_before->allFinite()) continue;
    const double allowance = 3.0 * std::sqrt(2.0) * noise.sigma(occluder_range);
    if (std::abs(occluder_before->norm() - occluder_range) > allowance) continue;
    // The beam next to the edge, now on the object, saw past the occluder before too.
    const Point2* end_before = previous_beam(point.beam);
    if (end_before == nullptr) continue;
    if (end_before->allFinite() && end_before->norm() <= occluder_before->norm() + allowance) continue;
    current_[k] = 1;
  }
  // An object cut by an edge of the scan is seen in part, and the sensor turning shows more or
  // less of it: none of its points supports motion.
  for (const ScanObject& object : current.objects) {
    if (!current.cutByScanEdge(object)) continue;
    for (std::uint32_t k = object.significant_points.begin; k < object.significant_points.end; ++k) current_[k] = 0;
  }
  previous_beams_.assign(current.points.begin(), current.points.end());
  poses_.push_back(StampedPose{stamp, sensor_pose});
  return current_;
}

}  // namespace laser_moving_obstacles
