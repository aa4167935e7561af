#include "laser_moving_obstacles/core/significant_points.h"

#include <algorithm>
#include <cmath>

#include "laser_moving_obstacles/core/float_bound.h"
#include "laser_moving_obstacles/core/object_points.h"
#include "laser_moving_obstacles/core/simplification_error.h"

namespace laser_moving_obstacles {

// Eqs. 6-8. Eq. 6 calls an outline point real when some beam of its neighbourhood H (the 5 beams
// beyond the object's end) reaches farther, and apparent when all of them are nearer. Read
// geometrically, what decides is the beam right beyond the end: when it is nearer, something in
// front hides where the object really ends, even if beams farther out (past a thin occluder such
// as a table leg) see the background; when it is farther, the object visibly ends there. So the
// nearest beam of H that tells anything decides, and the rest of H lets the test look past beams
// that tell nothing: NaN, and nothing either beyond the field of view. Per REP-117 a no-return
// (+inf, or at least range_max) is farther and a too-close reading (-inf, below range_min) is
// nearer. An end next to unknown beams only, or cut by the edge of the scan, is apparent.
OutlineNeighbour findOutlineNeighbour(const ScanView& scan, std::uint32_t beam, int direction,
                                     const SignificantPointParams& params) {
  const float range = scan.range(beam);
  for (int step = 1; step <= params.outline_neighbourhood; ++step) {
    const long neighbour = static_cast<long>(beam) + direction * step;
    if (neighbour < 0 || neighbour >= static_cast<long>(scan.size())) break;
    const std::uint32_t index = static_cast<std::uint32_t>(neighbour);
    switch (scan.status(index)) {
      case BeamStatus::NoReturn:
        return {OutlineNeighbour::Farther, index};
      case BeamStatus::TooClose:
        return {OutlineNeighbour::Nearer, index};
      case BeamStatus::Valid:
        return {scan.range(index) > range ? OutlineNeighbour::Farther : OutlineNeighbour::Nearer, index};
      case BeamStatus::Invalid:
        break;
    }
  }
  return {OutlineNeighbour::Unknown, beam};
}

namespace {

/// Whether the surface an object ends with goes on at `next` (the farther point beyond its end):
/// the object was only cut there because the surface is seen at a grazing angle, and that cut
/// moves with the sensor. `end` is the end point and `inner` a point of the object about mLen
/// before it; `next` continues the surface when it lies ahead of the end and within the noise of
/// the line through them.
bool surfaceContinues(const Point2& inner, const Point2& end, const Point2& next, double tolerance) {
  const Eigen::Vector2d along = (end - inner).cast<double>();
  const Eigen::Vector2d ahead = (next - end).cast<double>();
  if (along.squaredNorm() <= 0.0 || ahead.dot(along) <= 0.0) return false;
  return distanceToLine(next, inner, end) <= tolerance;
}

/// Least-squares line through the points of a run of an object's beams: its centroid and its unit
/// direction, oriented from `from` towards `towards`.
struct FittedLine {
  Eigen::Vector2d centroid;
  Eigen::Vector2d direction;
};

/// `s` holds the sums of x, y, xx, xy, yy over the run's beams, `inverse_n` 1/(their number).
FittedLine fitLine(const Eigen::Matrix<double, 5, 1>& s, double inverse_n, const Point2& from, const Point2& towards) {
  const double mx = s[0] * inverse_n, my = s[1] * inverse_n;
  const double cxx = s[2] * inverse_n - mx * mx, cxy = s[3] * inverse_n - mx * my,
               cyy = s[4] * inverse_n - my * my;
  // Principal axis of the 2x2 covariance, in closed form.
  const double half_difference = 0.5 * (cxx - cyy);
  const double largest = 0.5 * (cxx + cyy) + std::sqrt(half_difference * half_difference + cxy * cxy);
  Eigen::Vector2d direction = (cxx >= cyy) ? Eigen::Vector2d(largest - cyy, cxy) : Eigen::Vector2d(cxy, largest - cxx);
  const double norm = direction.norm();
  direction = norm > 0.0 ? Eigen::Vector2d(direction * (1.0 / norm))
                         : Eigen::Vector2d((towards - from).cast<double>().normalized());
  if (direction.dot((towards - from).cast<double>()) < 0.0) direction = -direction;
  return {Eigen::Vector2d(mx, my), direction};
}

/// Where two fitted lines cross, or `fallback` when they are (nearly) parallel or cross farther
/// than `max_distance` from it.
Point2 intersection(const FittedLine& a, const FittedLine& b, const Point2& fallback, double max_distance) {
  const double denominator = a.direction.x() * b.direction.y() - a.direction.y() * b.direction.x();
  if (std::fabs(denominator) < 1e-6) return fallback;
  const Eigen::Vector2d offset = b.centroid - a.centroid;
  const double t = (offset.x() * b.direction.y() - offset.y() * b.direction.x()) / denominator;
  const Eigen::Vector2d crossing = a.centroid + t * a.direction;
  if ((crossing - fallback.cast<double>()).norm() > max_distance) return fallback;
  return crossing.cast<float>();
}

}  // namespace

// Eqs. 9-10. F_t compares the legs of the polyline at l_i that are longer than mLen: when the leg
// to the next vertex is shorter, the next vertex after it is tried (k = k + 1, j = i + 1 + k).
// gamma_{i,j} is the angle between the two legs (eq. 10 writes it with the angles of eq. 2); we
// take each leg's direction from a line fitted to its beams, and gamma between the two directions
// pointing away from l_i, so that 180 deg is straight and 90 deg a square corner. We read the backward leg the same
// way as the forward one (extended to earlier vertices until it is longer than mLen), since the
// simplification keeps several close vertices around a noisy corner; of the vertices that then
// qualify, the sharpest within mLen of each other is the corner.
void SignificantPointFinder::find(const ScanView& scan, const SignificantPointParams& params,
                                  const RangeNoiseModel& noise, ScanFeatures& features) {
  features.significant_points.clear();
  constexpr double continuation_sigmas = 3.0;
  // Compared with the squared lengths of float vectors, in float.
  const float min_leg_squared = floatAtLeast(params.min_leg_length * params.min_leg_length);
  const double cos_min_angle = std::cos(params.min_corner_angle);
  const double cos_max_angle = std::cos(params.max_corner_angle);
  std::vector<CornerCandidate>& candidates = candidates_;
  std::vector<VertexSums>& vertex_sums = vertex_sums_;
  for (std::uint32_t object_index = 0; object_index < features.objects.size(); ++object_index) {
    ScanObject& object = features.objects[object_index];
    object.significant_points.begin = static_cast<std::uint32_t>(features.significant_points.size());
    const std::uint32_t* vertices = features.polyline_beams.data() + object.polyline.begin;
    const std::size_t count = object.polyline.size();
    auto add = [&](std::uint32_t beam, SignificantPointKind kind, bool apparent,
                   std::uint32_t occluder_beam = kNoBeam) {
      features.significant_points.push_back(
          SignificantPoint{features.point(beam), beam, object_index, kind, apparent, occluder_beam});
    };
    if (count == 0) {
      object.significant_points.end = object.significant_points.begin;
      continue;
    }
    const std::uint32_t first = vertices[0];
    const std::uint32_t last = vertices[count - 1];
    const std::uint32_t* object_beams = features.segment_beams.data() + object.beams.begin;
    const std::size_t object_size = object.beams.size();
    // Eqs. 6-8, and an end where the surface only leaves the segment at a grazing angle is not
    // where the object ends either: apparent.
    auto outlineIsApparent = [&](std::uint32_t end_beam, int direction, const OutlineNeighbour& neighbour) {
      if (neighbour.kind != OutlineNeighbour::Farther || scan.status(neighbour.beam) != BeamStatus::Valid) {
        return neighbour.kind != OutlineNeighbour::Farther;
      }
      const Point2& end = features.point(end_beam);
      std::size_t k = direction < 0 ? 0 : object_size - 1;
      const std::size_t stop = direction < 0 ? object_size - 1 : 0;
      while (k != stop && (features.point(object_beams[k]) - end).squaredNorm() < min_leg_squared) {
        k = direction < 0 ? k + 1 : k - 1;
      }
      const Point2& inner = features.point(object_beams[k]);
      const Point2& next = features.point(neighbour.beam);
      return surfaceContinues(inner, end, next, continuation_sigmas * noise.sigma(scan.range(neighbour.beam)));
    };
    // A nearer valid beam that hides the end is its occluder.
    auto addOutlineEnd = [&](std::uint32_t end_beam, int direction, SignificantPointKind kind) {
      const OutlineNeighbour neighbour = findOutlineNeighbour(scan, end_beam, direction, params);
      if (neighbour.kind == OutlineNeighbour::Nearer && scan.status(neighbour.beam) == BeamStatus::Valid) {
        add(end_beam, kind, true, neighbour.beam);
      } else {
        add(end_beam, kind, outlineIsApparent(end_beam, direction, neighbour));
      }
    };
    addOutlineEnd(first, -1, SignificantPointKind::FirstOutline);

    // Running sums of x, y, xx, xy, yy over the object's beams, kept at each vertex, for the line
    // fits of the legs. The vertices are some of the object's beams, in the same order.
    // Only grown: the loop below writes every entry the fits read, and a resize would zero the
    // entries each larger object adds again.
    if (vertex_sums.size() < count) vertex_sums.resize(count);
    while (reciprocals_.size() <= object_size) {
      reciprocals_.push_back(1.0 / static_cast<double>(reciprocals_.size()));
    }
    const Point2* points = features.points.data();
    Eigen::Matrix<double, 5, 1> running = Eigen::Matrix<double, 5, 1>::Zero();
    visitObjectPoints(features, object, [&](auto object_points) {
      for (std::size_t k = 0, vertex = 0; k < object_size; ++k) {
        const double x = object_points[k].x(), y = object_points[k].y();
        Eigen::Matrix<double, 5, 1> term;
        term << x, y, x * x, x * y, y * y;
        const bool at_vertex = vertex < count && object_points.beam(k) == vertices[vertex];
        if (at_vertex) vertex_sums[vertex].before = running;
        running += term;
        if (at_vertex) {
          vertex_sums[vertex].through = running;
          vertex_sums[vertex++].position = k;
        }
      }
    });
    object.centroid = Eigen::Vector2d(running[0], running[1]) / static_cast<double>(object_size);
    // The line through the beams from vertex `first` through vertex `last`.
    const auto fitLeg = [&](std::size_t first, std::size_t last, const Point2& from, const Point2& towards) {
      const VertexSums &start = vertex_sums[first], &end = vertex_sums[last];
      // 1/n looked up, not divided for
      return fitLine(end.through - start.before, reciprocals_[end.position + 1 - start.position], from, towards);
    };

    candidates.clear();
    leg_ends_.reset(points, vertices, count, min_leg_squared);
    for (std::size_t i = 1; i + 1 < count; ++i) {
      const Point2& here = points[vertices[i]];
      const std::size_t previous = leg_ends_.backward(i);
      const std::size_t next = leg_ends_.forward(i);
      // The legs only end short at the object's ends.
      if ((previous == 0 && leg_ends_.near(0, i)) || (next + 1 == count && leg_ends_.near(next, i))) {
        continue;  // a leg shorter than mLen: not a corner (eq. 9, first case)
      }
      // Each leg's direction is the line fitted to the beams it spans, so that the noise of
      // single points does not make corners.
      const FittedLine backward = fitLeg(previous, i, here, points[vertices[previous]]);
      const FittedLine forward = fitLeg(i, next, here, points[vertices[next]]);
      // gamma in [delta_m, delta_M]  <=>  cos(delta_M) <= cos(gamma) <= cos(delta_m)
      const double cos_angle = backward.direction.dot(forward.direction);
      if (cos_angle >= cos_max_angle && cos_angle <= cos_min_angle) {
        // The corner itself is where the two legs' lines cross, which the noise of the vertex's
        // own range does not move.
        candidates.push_back(
            {vertices[i], cos_angle, intersection(backward, forward, here, params.min_leg_length)});
      }
    }
    // The sharpest candidate wins over the others within mLen of it.
    std::sort(candidates.begin(), candidates.end(),
              [](const CornerCandidate& a, const CornerCandidate& b) { return a.cos_angle > b.cos_angle; });
    const std::size_t inner_begin = features.significant_points.size();
    for (const CornerCandidate& candidate : candidates) {
      const Point2& position = candidate.position;
      bool suppressed = false;
      for (std::size_t k = inner_begin; k < features.significant_points.size(); ++k) {
        if ((features.significant_points[k].position - position).squaredNorm() < min_leg_squared) {
          suppressed = true;
          break;
        }
      }
      if (!suppressed) {
        features.significant_points.push_back(SignificantPoint{
            candidate.position, candidate.beam, object_index, SignificantPointKind::InnerCorner, false, kNoBeam});
      }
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
      addOutlineEnd(last, +1, SignificantPointKind::LastOutline);
    }
    object.significant_points.end = static_cast<std::uint32_t>(features.significant_points.size());
  }
}

}  // namespace laser_moving_obstacles
