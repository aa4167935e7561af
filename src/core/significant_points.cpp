#include "laser_moving_obstacles/core/significant_points.h"

#include <algorithm>
#include <cmath>

#include "laser_moving_obstacles/core/simplification_error.h"

namespace laser_moving_obstacles {

// Eqs. 6-8. The outline point is real when some beam of its neighbourhood (the beams beyond the
// object's end) reaches farther: the object visibly ends there. When none does, something nearer
// hides where it really ends and the point is apparent. Per REP-117, a no-return (+inf, or at
// least range_max) is farther and a too-close reading (-inf, below range_min) is nearer; NaN and
// beams beyond the field of view tell nothing, so an object cut off by the edge of the scan, or
// seen only next to unknown beams, is apparent.
bool isApparentOutline(const ScanView& scan, std::uint32_t beam, int direction,
                       const SignificantPointParams& params) {
  const float range = scan.range(beam);
  for (int step = 1; step <= params.outline_neighbourhood; ++step) {
    const long neighbour = static_cast<long>(beam) + direction * step;
    if (neighbour < 0 || neighbour >= static_cast<long>(scan.size())) break;
    switch (scan.status(static_cast<std::size_t>(neighbour))) {
      case BeamStatus::NoReturn:
        return false;
      case BeamStatus::Valid:
        if (scan.range(static_cast<std::size_t>(neighbour)) > range) return false;
        break;
      case BeamStatus::TooClose:
      case BeamStatus::Invalid:
        break;
    }
  }
  return true;
}

namespace {

/// rad, interior angle at `vertex` between the legs to `previous` and `next` (180 deg: straight).
double interiorAngle(const Point2& previous, const Point2& vertex, const Point2& next) {
  const Eigen::Vector2d a = (previous - vertex).cast<double>();
  const Eigen::Vector2d b = (next - vertex).cast<double>();
  return std::atan2(std::fabs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

}  // namespace

// Eqs. 9-10. F_t compares the legs of the polyline at l_i that are longer than mLen: when the leg
// to the next vertex is shorter, the next vertex after it is tried (k = k + 1, j = i + 1 + k).
// gamma_{i,j} is the angle between the two legs, which we compute from their vectors (eq. 10's
// sum of betas is that angle written with the angles of eq. 2). We read the backward leg the same
// way as the forward one (extended to earlier vertices until it is longer than mLen), since the
// simplification keeps several close vertices around a noisy corner; of the vertices that then
// qualify, the sharpest within mLen of each other is the corner.
void SignificantPointFinder::find(const ScanView& scan, const SignificantPointParams& params,
                                  ScanFeatures& features) {
  features.significant_points.clear();
  const double min_leg_squared = params.min_leg_length * params.min_leg_length;
  std::vector<CornerCandidate>& candidates = candidates_;
  for (std::uint32_t object_index = 0; object_index < features.objects.size(); ++object_index) {
    ScanObject& object = features.objects[object_index];
    object.significant_points.begin = static_cast<std::uint32_t>(features.significant_points.size());
    const std::uint32_t* vertices = features.polyline_beams.data() + object.polyline.begin;
    const std::size_t count = object.polyline.size();
    auto add = [&](std::uint32_t beam, SignificantPointKind kind, bool apparent) {
      features.significant_points.push_back(
          SignificantPoint{features.point(beam), beam, object_index, kind, apparent});
    };
    if (count == 0) {
      object.significant_points.end = object.significant_points.begin;
      continue;
    }
    const std::uint32_t first = vertices[0];
    const std::uint32_t last = vertices[count - 1];
    add(first, SignificantPointKind::FirstOutline, isApparentOutline(scan, first, -1, params));

    candidates.clear();
    for (std::size_t i = 1; i + 1 < count; ++i) {
      const Point2& here = features.point(vertices[i]);
      std::size_t previous = i;
      while (previous > 0 &&
             (here - features.point(vertices[previous])).squaredNorm() < min_leg_squared) {
        --previous;
      }
      std::size_t next = i;
      while (next + 1 < count &&
             (features.point(vertices[next]) - here).squaredNorm() < min_leg_squared) {
        ++next;
      }
      if ((here - features.point(vertices[previous])).squaredNorm() < min_leg_squared ||
          (features.point(vertices[next]) - here).squaredNorm() < min_leg_squared) {
        continue;  // a leg shorter than mLen: not a corner (eq. 9, first case)
      }
      const double angle = interiorAngle(features.point(vertices[previous]), here,
                                         features.point(vertices[next]));
      if (angle >= params.min_corner_angle && angle <= params.max_corner_angle) {
        candidates.push_back({vertices[i], angle});
      }
    }
    // The sharpest candidate wins over the others within mLen of it.
    std::sort(candidates.begin(), candidates.end(),
              [](const CornerCandidate& a, const CornerCandidate& b) { return a.angle < b.angle; });
    const std::size_t inner_begin = features.significant_points.size();
    for (const CornerCandidate& candidate : candidates) {
      const Point2& position = features.point(candidate.beam);
      bool suppressed = false;
      for (std::size_t k = inner_begin; k < features.significant_points.size(); ++k) {
        if ((features.significant_points[k].position - position).squaredNorm() < min_leg_squared) {
          suppressed = true;
          break;
        }
      }
      if (!suppressed) add(candidate.beam, SignificantPointKind::InnerCorner, false);
    }
    std::sort(features.significant_points.begin() + static_cast<long>(inner_begin),
              features.significant_points.end(),
              [](const SignificantPoint& a, const SignificantPoint& b) { return a.beam < b.beam; });

    // Eccentricity test for round objects.
    if (features.significant_points.size() == inner_begin && count > 2) {
      const Point2& a = features.point(first);
      const Point2& b = features.point(last);
      double farthest_distance = 0.0;
      std::uint32_t farthest_beam = first;
      for (std::size_t i = 1; i + 1 < count; ++i) {
        const double distance = distanceToLine(features.point(vertices[i]), a, b);
        if (distance > farthest_distance) {
          farthest_distance = distance;
          farthest_beam = vertices[i];
        }
      }
      if (farthest_distance > params.eccentricity_ratio * (b - a).norm()) {
        add(farthest_beam, SignificantPointKind::Eccentric, false);
      }
    }
    if (count > 1) {
      add(last, SignificantPointKind::LastOutline, isApparentOutline(scan, last, +1, params));
    }
    object.significant_points.end = static_cast<std::uint32_t>(features.significant_points.size());
  }
}

}  // namespace laser_moving_obstacles
