#include "laser_moving_obstacles/core/significant_points.h"

#include <algorithm>
#include <cmath>

#include "laser_moving_obstacles/core/float_bound.h"
#include "laser_moving_obstacles/core/object_points.h"
#include "laser_moving_obstacles/core/line_distance.h"

namespace laser_moving_obstacles {

// Eqs. 6-8: the nearest beam of the neighbourhood H that tells anything decides (NaN beams and
// those beyond the field of view do not; per REP-117 a no-return is farther, a too-close reading
// nearer); an end next to unknown beams only is apparent. See docs/decisions/0006.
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

/// Whether the surface an object ends with goes on at `next`, the farther point beyond its `end`
/// (cut only by a grazing angle): ahead of `end` and within `tolerance` of the line from `inner`,
/// a point of the object about mLen before it.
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

/// The significant point on `beam` of object `object_index`.
SignificantPoint pointOnBeam(const ScanFeatures& features, std::uint32_t beam, std::uint32_t object_index,
                             SignificantPointKind kind, bool apparent, std::uint32_t occluder_beam = kNoBeam) {
  return SignificantPoint{features.point(beam), beam, object_index, kind, apparent, occluder_beam};
}

/// Whether the outline point on `end_beam` is apparent: by eqs. 6-8 from `neighbour`, or because
/// the object's surface only leaves it at a grazing angle (it goes on at the farther beam).
bool outlineIsApparent(const ScanView& scan, const ScanFeatures& features, const ScanObject& object,
                       std::uint32_t end_beam, int direction, const OutlineNeighbour& neighbour,
                       float min_leg_squared, const RangeNoiseModel& noise) {
  constexpr double continuation_sigmas = 3.0;
  if (neighbour.kind != OutlineNeighbour::Farther || scan.status(neighbour.beam) != BeamStatus::Valid) {
    return neighbour.kind != OutlineNeighbour::Farther;
  }
  const std::uint32_t* object_beams = features.segment_beams.data() + object.beams.begin;
  const std::size_t object_size = object.beams.size();
  const Point2& end = features.point(end_beam);
  std::size_t k = direction < 0 ? 0 : object_size - 1;
  const std::size_t stop = direction < 0 ? object_size - 1 : 0;
  while (k != stop && (features.point(object_beams[k]) - end).squaredNorm() < min_leg_squared) {
    k = direction < 0 ? k + 1 : k - 1;
  }
  const Point2& inner = features.point(object_beams[k]);
  const Point2& next = features.point(neighbour.beam);
  return surfaceContinues(inner, end, next, continuation_sigmas * noise.sigma(scan.range(neighbour.beam)));
}

/// Adds the outline point on `end_beam` of object `object_index` (`direction` -1 for its first,
/// +1 for its last); a nearer valid beam that hides the end is its occluder.
void addOutlineEnd(const ScanView& scan, const SignificantPointParams& params, const RangeNoiseModel& noise,
                   float min_leg_squared, std::uint32_t object_index, std::uint32_t end_beam, int direction,
                   SignificantPointKind kind, ScanFeatures& features) {
  const OutlineNeighbour neighbour = findOutlineNeighbour(scan, end_beam, direction, params);
  if (neighbour.kind == OutlineNeighbour::Nearer && scan.status(neighbour.beam) == BeamStatus::Valid) {
    features.significant_points.push_back(pointOnBeam(features, end_beam, object_index, kind, true, neighbour.beam));
  } else {
    const bool apparent = outlineIsApparent(scan, features, features.objects[object_index], end_beam, direction,
                                            neighbour, min_leg_squared, noise);
    features.significant_points.push_back(pointOnBeam(features, end_beam, object_index, kind, apparent));
  }
}

/// The eccentricity test of a round object: its vertex farthest from the chord between its
/// outline points, when farther than `ratio` times the chord.
void addEccentricPoint(const std::uint32_t* vertices, std::size_t count, double ratio, std::uint32_t object_index,
                       ScanFeatures& features) {
  const std::uint32_t first = vertices[0];
  const Point2& a = features.point(first);
  const Point2& b = features.point(vertices[count - 1]);
  double farthest_distance = 0.0;
  std::uint32_t farthest_beam = first;
  for (std::size_t i = 1; i + 1 < count; ++i) {
    const double distance = distanceToLine(features.point(vertices[i]), a, b);
    if (distance > farthest_distance) {
      farthest_distance = distance;
      farthest_beam = vertices[i];
    }
  }
  if (farthest_distance > ratio * (b - a).norm()) {
    features.significant_points.push_back(
        pointOnBeam(features, farthest_beam, object_index, SignificantPointKind::Eccentric, false));
  }
}

}  // namespace

void SignificantPointFinder::sumVertexRuns(const ScanFeatures& features, ScanObject& object,
                                           const std::uint32_t* vertices, std::size_t count) {
  const std::size_t object_size = object.beams.size();
  // Only grown: the loop below writes every entry the fits read, and a resize would zero the
  // entries each larger object adds again.
  if (vertex_sums_.size() < count) vertex_sums_.resize(count);
  while (reciprocals_.size() <= object_size) {
    reciprocals_.push_back(1.0 / static_cast<double>(reciprocals_.size()));
  }
  std::vector<VertexSums>& vertex_sums = vertex_sums_;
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
}

// Eqs. 9-10: legs longer than mLen (k = k + 1, j = i + 1 + k while shorter), gamma_{i,j} between
// the directions of lines fitted to them, pointing away from l_i (docs/decisions/0007).
void SignificantPointFinder::findCornerCandidates(const Point2* points, const std::uint32_t* vertices,
                                                  std::size_t count, const CornerTest& test) {
  // The line through the beams from vertex `first` through vertex `last`.
  const auto fitLeg = [&](std::size_t first, std::size_t last, const Point2& from, const Point2& towards) {
    const VertexSums &start = vertex_sums_[first], &end = vertex_sums_[last];
    // 1/n looked up, not divided for
    return fitLine(end.through - start.before, reciprocals_[end.position + 1 - start.position], from, towards);
  };
  candidates_.clear();
  leg_ends_.reset(points, vertices, count, test.min_leg_squared);
  for (std::size_t i = 1; i + 1 < count; ++i) {
    const Point2& here = points[vertices[i]];
    const std::size_t previous = leg_ends_.backward(i);
    const std::size_t next = leg_ends_.forward(i);
    // The legs only end short at the object's ends.
    if ((previous == 0 && leg_ends_.near(0, i)) || (next + 1 == count && leg_ends_.near(next, i))) {
      continue;  // a leg shorter than mLen: not a corner (eq. 9, first case)
    }
    const FittedLine backward = fitLeg(previous, i, here, points[vertices[previous]]);
    const FittedLine forward = fitLeg(i, next, here, points[vertices[next]]);
    // gamma in [delta_m, delta_M]  <=>  cos(delta_M) <= cos(gamma) <= cos(delta_m)
    const double cos_angle = backward.direction.dot(forward.direction);
    if (cos_angle >= test.cos_max_angle && cos_angle <= test.cos_min_angle) {
      // The corner is where the two legs' lines cross, which the vertex's own range noise does not move.
      candidates_.push_back({vertices[i], cos_angle, intersection(backward, forward, here, test.min_leg_length)});
    }
  }
}

void SignificantPointFinder::addInnerCorners(std::uint32_t object_index, float min_leg_squared,
                                             ScanFeatures& features) {
  std::vector<CornerCandidate>& candidates = candidates_;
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
}

void SignificantPointFinder::find(const ScanView& scan, const SignificantPointParams& params,
                                  const RangeNoiseModel& noise, ScanFeatures& features) {
  features.significant_points.clear();
  CornerTest test;
  // Compared with the squared lengths of float vectors, in float.
  test.min_leg_squared = floatAtLeast(params.min_leg_length * params.min_leg_length);
  test.cos_min_angle = std::cos(params.min_corner_angle);
  test.cos_max_angle = std::cos(params.max_corner_angle);
  test.min_leg_length = params.min_leg_length;
  for (std::uint32_t object_index = 0; object_index < features.objects.size(); ++object_index) {
    ScanObject& object = features.objects[object_index];
    object.significant_points.begin = static_cast<std::uint32_t>(features.significant_points.size());
    const std::uint32_t* vertices = features.polyline_beams.data() + object.polyline.begin;
    const std::size_t count = object.polyline.size();
    if (count == 0) {
      object.significant_points.end = object.significant_points.begin;
      continue;
    }
    addOutlineEnd(scan, params, noise, test.min_leg_squared, object_index, vertices[0], -1,
                  SignificantPointKind::FirstOutline, features);
    sumVertexRuns(features, object, vertices, count);
    findCornerCandidates(features.points.data(), vertices, count, test);
    const std::size_t inner_begin = features.significant_points.size();
    addInnerCorners(object_index, test.min_leg_squared, features);
    if (features.significant_points.size() == inner_begin && count > 2) {
      addEccentricPoint(vertices, count, params.eccentricity_ratio, object_index, features);
    }
    if (count > 1) {
      addOutlineEnd(scan, params, noise, test.min_leg_squared, object_index, vertices[count - 1], +1,
                    SignificantPointKind::LastOutline, features);
    }
    object.significant_points.end = static_cast<std::uint32_t>(features.significant_points.size());
  }
}

}  // namespace laser_moving_obstacles
