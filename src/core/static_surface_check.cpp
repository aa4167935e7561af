#include "laser_moving_obstacles/core/static_surface_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

void StaticSurfaceCheck::reset() {
  head_ = 0;
  count_ = 0;
}

void StaticSurfaceCheck::remember(double stamp, const Pose2& sensor_pose, const ScanFeatures& features,
                                  double keep) {
  // Forget what is older than needed, but keep one scan beyond `keep` to compare with.
  while (count_ >= 2 && exceeds(stamp - scans_[(head_ + 1) % scans_.size()].stamp, keep)) {
    head_ = (head_ + 1) % scans_.size();
    --count_;
  }
  if (count_ == scans_.size()) {
    // Grow the ring, oldest first, so that its order survives.
    std::rotate(scans_.begin(), scans_.begin() + static_cast<long>(head_), scans_.end());
    head_ = 0;
    scans_.resize(std::max<std::size_t>(4, 2 * scans_.size()));
  }
  RememberedScan& slot = scans_[(head_ + count_) % scans_.size()];
  ++count_;
  slot.stamp = stamp;
  slot.sensor_pose = sensor_pose;
  slot.geometry = features.geometry;
  slot.points = features.points;
  slot.beam_status = features.beam_status;
}

double StaticSurfaceCheck::seenBeforeFraction(const ScanFeatures& features, const ScanObject& object,
                                              const Pose2& sensor_pose, double stamp, double age,
                                              double tolerance, const RangeNoiseModel& noise,
                                              std::size_t max_checks) const {
  // The newest scan at least `age` older.
  const RememberedScan* older = nullptr;
  for (std::size_t k = count_; k-- > 0;) {
    const RememberedScan& candidate = scans_[(head_ + k) % scans_.size()];
    if (exceeds(stamp - candidate.stamp, age)) {
      older = &candidate;
      break;
    }
  }
  if (older == nullptr || older->points.empty() || !(older->geometry.angle_increment > 0.f)) return -1.0;

  const Pose2 older_from_current = older->sensor_pose.inverse() * sensor_pose;
  const std::size_t count = object.beams.size();
  const std::size_t step = std::max<std::size_t>(1, (count + max_checks - 1) / std::max<std::size_t>(1, max_checks));
  std::size_t seen = 0, checked = 0;
  for (std::size_t i = 0; i < count; i += step) {
    const Point2& point = features.point(features.segment_beams[object.beams.begin + i]);
    const Eigen::Vector2d in_older = older_from_current.transform(point.cast<double>());
    const double range = in_older.norm();
    const double bearing = std::atan2(in_older.y(), in_older.x());
    const long beam = std::lround((bearing - older->geometry.angle_min) / older->geometry.angle_increment);
    // The two beams around the bearing, so that the point falls between them.
    double nearest_difference = std::numeric_limits<double>::infinity();
    bool observed = false;
    for (long b = beam - 1; b <= beam + 1; ++b) {
      if (b < 0 || b >= static_cast<long>(older->points.size())) continue;
      const float older_range = rangeOfBeam(older->points, older->beam_status, static_cast<std::size_t>(b));
      // No return: the beam passed the point's place and found nothing up to range_max.
      if (older_range == std::numeric_limits<float>::infinity()) {
        observed = observed || range < older->geometry.range_max;
        continue;
      }
      if (!std::isfinite(older_range)) continue;
      // A return well in front of the point: it was hidden then, nothing is known.
      if (older_range < range - tolerance - 3.0 * std::sqrt(2.0) * noise.sigma(range)) continue;
      observed = true;
      nearest_difference = std::min(nearest_difference, std::fabs(older_range - range));
    }
    if (!observed) continue;
    ++checked;
    if (nearest_difference <= tolerance + 3.0 * std::sqrt(2.0) * noise.sigma(range)) ++seen;
  }
  return checked == 0 ? -1.0 : static_cast<double>(seen) / static_cast<double>(checked);
}

}  // namespace laser_moving_obstacles
