#include "laser_moving_obstacles/core/static_surface_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

double StaticSurfaceCheck::stampOlderThan(double stamp, double age) const {
  const RememberedScan* older = newestOlderThan(stamp, age);
  return older == nullptr ? NAN : older->stamp;
}

namespace {

/// tan(pi / 8).
constexpr double kTanEighthPi = 0.41421356237309505;

/// rad, how far approximateBearing() may be off atan2: the first term its series leaves out,
/// tan(pi / 8)^15 / 15 < 1.3e-7, and the rounding, with room to spare.
constexpr double kBearingError = 1e-6;

/// atan2(y, x) to within kBearingError, for a point other than the origin.
double approximateBearing(double x, double y) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double t = steep ? ax / ay : ay / ax;  // tangent of the angle folded into [0, pi/4]
  // Above tan(pi/8), atan t = pi/4 + atan((t - 1) / (t + 1)): the series' argument stays within
  // tan(pi/8), where its terms fall fast.
  const bool upper = t > kTanEighthPi;
  const double z = upper ? (t - 1.0) / (t + 1.0) : t;
  const double z2 = z * z;
  // atan z = z - z^3/3 + z^5/5 - ... - z^13/13: an alternating series whose terms shrink, so it
  // is off by less than the first term left out.
  double angle =
      z * (1.0 + z2 * (-1.0 / 3.0 +
                       z2 * (1.0 / 5.0 +
                             z2 * (-1.0 / 7.0 + z2 * (1.0 / 9.0 + z2 * (-1.0 / 11.0 + z2 * (1.0 / 13.0)))))));
  if (upper) angle += 0.25 * M_PI;
  if (steep) angle = 0.5 * M_PI - angle;
  if (x < 0.0) angle = M_PI - angle;
  return std::signbit(y) ? -angle : angle;
}

/// nearestBeam(), inlined where the check calls it.
inline long nearestBeamOf(const ScanGeometry& geometry, const Eigen::Vector2d& point) {
  const double increment = geometry.angle_increment;
  if (increment > 0.0 && (point.x() != 0.0 || point.y() != 0.0)) {
    // In beams: where the approximate bearing falls, and how far it may be from where atan2 falls
    // (its error, the rounding of both, and a margin).
    const double position = (approximateBearing(point.x(), point.y()) - geometry.angle_min) / increment;
    if (std::fabs(position) < 1e6) {
      const double uncertainty = (kBearingError + 1e-12) / increment + 1e-12 * std::fabs(position);
      long below = static_cast<long>(position);
      if (position < static_cast<double>(below)) --below;
      const double fraction = position - static_cast<double>(below);
      if (std::fabs(fraction - 0.5) > uncertainty) return fraction < 0.5 ? below : below + 1;
    }
  }
  const double position = (std::atan2(point.y(), point.x()) - geometry.angle_min) / geometry.angle_increment;
  // A point of no direction (NaN), or a bearing millions of beams away: no beam is near it.
  if (!(std::fabs(position) < kFarFromEveryBeam)) return kNoNearBeam;
  return std::lround(position);
}

}  // namespace

long nearestBeam(const ScanGeometry& geometry, const Eigen::Vector2d& point) { return nearestBeamOf(geometry, point); }

void StaticSurfaceCheck::reset() {
  head_ = 0;
  count_ = 0;
  comparison_cache_ = ComparisonCache();
}

void StaticSurfaceCheck::remember(double stamp, const Pose2& sensor_pose, const ScanFeatures& features,
                                  double keep) {
  comparison_cache_ = ComparisonCache();  // it points into the ring, which changes now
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

const StaticSurfaceCheck::RememberedScan* StaticSurfaceCheck::newestOlderThan(double stamp, double age) const {
  for (std::size_t k = count_; k-- > 0;) {
    const RememberedScan& candidate = scans_[(head_ + k) % scans_.size()];
    if (exceeds(stamp - candidate.stamp, age)) {
      if (candidate.points.empty() || !(candidate.geometry.angle_increment > 0.f)) return nullptr;
      return &candidate;
    }
  }
  return nullptr;
}

namespace {

/// Whether the beams of a scan passing within `lateral` (m) of a place at `range` and `bearing`
/// (its sensor frame), the bracketing ones too, returned from more than `radial` (m) beyond it:
/// every one that returned, and at least one (docs/decisions/0018).
bool seenEmptyAround(const std::vector<Point2>& points, const std::vector<BeamStatus>& beam_status,
                     const ScanGeometry& geometry, double range, double bearing, double lateral, double radial) {
  if (!(range > lateral)) return false;
  const double half_width = std::asin(lateral / range);
  const double first = std::floor((bearing - half_width - geometry.angle_min) / geometry.angle_increment);
  const double last = std::ceil((bearing + half_width - geometry.angle_min) / geometry.angle_increment);
  if (first < 0.0 || last > static_cast<double>(points.size()) - 1.0) return false;
  const float beyond = static_cast<float>(range + radial);
  bool seen_beyond = false;
  for (std::size_t b = static_cast<std::size_t>(first); b <= static_cast<std::size_t>(last); ++b) {
    const float beam_range = rangeOfBeam(points, beam_status, b);
    if (beam_range == std::numeric_limits<float>::infinity()) continue;  // no return
    if (!(std::isfinite(beam_range) && beam_range > beyond)) return false;
    seen_beyond = true;
  }
  return seen_beyond;
}

}  // namespace

const StaticSurfaceCheck::Comparison& StaticSurfaceCheck::comparisonWith(const RememberedScan& older,
                                                                        const Pose2& sensor_pose) const {
  ComparisonCache& cache = comparison_cache_;
  const bool same = cache.comparison.older == &older && cache.sensor_pose.x == sensor_pose.x &&
                    cache.sensor_pose.y == sensor_pose.y && cache.sensor_pose.yaw == sensor_pose.yaw;
  if (!same) {
    cache.sensor_pose = sensor_pose;
    cache.comparison.older = &older;
    cache.comparison.older_from_current = older.sensor_pose.inverse() * sensor_pose;
    cache.comparison.earlier = newestOlderThan(older.stamp, 0.0);
    if (cache.comparison.earlier != nullptr)
      cache.comparison.earlier_from_current = cache.comparison.earlier->sensor_pose.inverse() * sensor_pose;
  }
  return cache.comparison;
}

StaticSurfaceCheck::PlaceCounts StaticSurfaceCheck::countPlaces(const Comparison& comparison,
                                                               const ScanFeatures& features, const ScanObject& object,
                                                               double tolerance, const RangeNoiseModel& noise,
                                                               std::size_t max_checks, double free_fraction_needed) {
  const RememberedScan& older = *comparison.older;
  // A copy, whose rotation is worked out once for all the points.
  const Pose2 older_from_current = comparison.older_from_current;
  const bool count_free = free_fraction_needed >= 0.0;
  const std::size_t count = object.beams.size();
  const std::size_t step = std::max<std::size_t>(1, (count + max_checks - 1) / std::max<std::size_t>(1, max_checks));
  // Once more points than this are not free, the free fraction needed cannot be reached.
  const double most_not_free = (1.0 - free_fraction_needed) * static_cast<double>((count + step - 1) / step);
  PlaceCounts counts;
  for (std::size_t i = 0; i < count; i += step) {
    const Point2& point = features.point(features.segment_beams[object.beams.begin + i]);
    const Eigen::Vector2d in_older = older_from_current.transform(point.cast<double>());
    const double range = in_older.norm();
    const long beam = nearestBeamOf(older.geometry, in_older);
    const double margin = tolerance + 3.0 * std::sqrt(2.0) * noise.sigma(range);
    // The two beams around the bearing, so that the point falls between them.
    double nearest_difference = std::numeric_limits<double>::infinity();
    bool observed = false;
    for (long b = beam - 1; b <= beam + 1; ++b) {
      if (b < 0 || b >= static_cast<long>(older.points.size())) continue;
      const float older_range = rangeOfBeam(older.points, older.beam_status, static_cast<std::size_t>(b));
      // No return: the beam passed the point's place and found nothing up to range_max.
      if (older_range == std::numeric_limits<float>::infinity()) {
        observed = observed || range < older.geometry.range_max;
        continue;
      }
      if (!std::isfinite(older_range)) continue;
      // A return well in front of the point: it was hidden then, nothing is known.
      if (older_range < range - margin) continue;
      observed = true;
      nearest_difference = std::min(nearest_difference, std::fabs(older_range - range));
    }
    if (!observed) continue;
    ++counts.checked;
    if (nearest_difference <= margin) {
      ++counts.surface;
    } else if (count_free && seenEmptyAround(older.points, older.beam_status, older.geometry, range,
                                             std::atan2(in_older.y(), in_older.x()), tolerance, margin)) {
      const RememberedScan& earlier = *comparison.earlier;
      const Eigen::Vector2d in_earlier = comparison.earlier_from_current.transform(point.cast<double>());
      if (seenEmptyAround(earlier.points, earlier.beam_status, earlier.geometry, in_earlier.norm(),
                          std::atan2(in_earlier.y(), in_earlier.x()), tolerance, margin))
        ++counts.free;
    }
    if (count_free && static_cast<double>(counts.checked - counts.free) > most_not_free) break;
  }
  return counts;
}

std::optional<double> StaticSurfaceCheck::fractionOnSurfaceSeenBefore(const ScanFeatures& features,
                                                                     const ScanObject& object,
                                                                     const Pose2& sensor_pose, double stamp,
                                                                     double age, double tolerance,
                                                                     const RangeNoiseModel& noise,
                                                                     std::size_t max_checks) const {
  const RememberedScan* older = newestOlderThan(stamp, age);
  if (older == nullptr) return std::nullopt;
  const PlaceCounts counts =
      countPlaces(comparisonWith(*older, sensor_pose), features, object, tolerance, noise, max_checks, -1.0);
  if (counts.checked == 0) return std::nullopt;
  return static_cast<double>(counts.surface) / static_cast<double>(counts.checked);
}

std::size_t StaticSurfaceCheck::freeSpaceEntryCheckedPoints(const ScanFeatures& features, const ScanObject& object,
                                                            const Pose2& sensor_pose, double stamp,
                                                            const FreeSpaceEntryCriteria& criteria) const {
  const double fraction = criteria.fraction;
  const RememberedScan* older = newestOlderThan(stamp, criteria.age);
  if (older == nullptr || exceeds(stamp - older->stamp, criteria.max_age) || !(fraction >= 0.0 && fraction <= 1.0))
    return 0;
  const Comparison& comparison = comparisonWith(*older, sensor_pose);
  if (comparison.earlier == nullptr) return 0;
  const PlaceCounts counts = countPlaces(comparison, features, object, criteria.tolerance, criteria.noise,
                                         criteria.max_checks, fraction);
  if (counts.checked == 0 || counts.checked < criteria.min_checked) return 0;
  return static_cast<double>(counts.free) / static_cast<double>(counts.checked) >= fraction ? counts.checked : 0;
}

}  // namespace laser_moving_obstacles
