#include "laser_moving_obstacles/core/displacement.h"

#include <algorithm>

namespace laser_moving_obstacles {

namespace {

/// +1 when the visible part of an apparent point's object lies towards higher beams, -1 lower.
int visibleSide(SignificantPointKind kind) {
  return kind == SignificantPointKind::LastOutline ? -1 : +1;
}

/// Index of the significant point of the same object as points[index] whose beam is nearest on
/// the side `direction` (+1 higher beams, -1 lower), else on the other side; -1 when none.
/// Points are grouped by object.
long adjacentSignificantPoint(const std::vector<SignificantPoint>& points, std::size_t index,
                              int direction) {
  const std::uint32_t object = points[index].object;
  std::size_t first = index, last = index + 1;
  while (first > 0 && points[first - 1].object == object) --first;
  while (last < points.size() && points[last].object == object) ++last;
  const std::int64_t beam = points[index].beam;
  for (int side : {direction, -direction}) {
    long best = -1;
    std::int64_t best_gap = 0;
    for (std::size_t k = first; k < last; ++k) {
      if (k == index) continue;
      const std::int64_t gap = (static_cast<std::int64_t>(points[k].beam) - beam) * side;
      if (gap <= 0) continue;
      if (best < 0 || gap < best_gap) {
        best = static_cast<long>(k);
        best_gap = gap;
      }
    }
    if (best >= 0) return best;
  }
  return -1;
}

}  // namespace

Eigen::Vector2d projectOntoLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  const Eigen::Vector2d direction = b - a;
  const double length_squared = direction.squaredNorm();
  if (length_squared <= 0.0) return a;
  return a + direction * ((p - a).dot(direction) / length_squared);
}

std::optional<Eigen::Vector2d> pairDisplacement(const PairEnd& v1, const PairEnd& v2) {
  if (!v1.apparent && !v2.apparent) return Eigen::Vector2d(v2.position - v1.position);  // eq. 11
  if (v2.apparent) {  // eq. 12, first case: o on the line through v1 and its neighbour
    if (!v1.adjacent) return std::nullopt;
    const Eigen::Vector2d o = projectOntoLine(v2.position, v1.position, *v1.adjacent);
    return Eigen::Vector2d(v2.position - o);
  }
  // eq. 12, second case: v1 apparent, o on the line through v2 and its neighbour
  if (!v2.adjacent) return std::nullopt;
  const Eigen::Vector2d o = projectOntoLine(v1.position, v2.position, *v2.adjacent);
  return Eigen::Vector2d(o - v1.position);
}

const std::vector<ObjectDisplacement>& DisplacementEstimator::estimate(
    const std::vector<SignificantPoint>& previous_points, const std::vector<Point2>& moved_previous,
    const ScanFeatures& current, const std::vector<SignificantPointPair>& pairs,
    const std::vector<std::uint8_t>* previous_support, const std::vector<std::uint8_t>* current_support) {
  displacements_.assign(current.objects.size(), ObjectDisplacement());
  samples_.clear();
  const std::vector<SignificantPoint>& current_points = current.significant_points;
  if (previous_support && previous_support->size() != previous_points.size()) previous_support = nullptr;
  if (current_support && current_support->size() != current_points.size()) current_support = nullptr;
  const auto supports = [](const std::vector<std::uint8_t>* support, std::uint32_t k, const SignificantPoint& point) {
    return support ? (*support)[k] != 0 : !point.apparent;
  };
  for (const SignificantPointPair& pair : pairs) {
    const SignificantPoint& previous_point = previous_points[pair.previous];
    const SignificantPoint& current_point = current_points[pair.current];
    PairEnd v1, v2;
    v1.position = moved_previous[pair.previous].cast<double>();
    v1.apparent = previous_point.apparent;
    v2.position = current_point.position.cast<double>();
    v2.apparent = current_point.apparent;
    if (v2.apparent) {
      const long k = adjacentSignificantPoint(previous_points, pair.previous,
                                              visibleSide(current_point.kind));
      if (k >= 0) v1.adjacent = moved_previous[static_cast<std::size_t>(k)].cast<double>();
    } else if (v1.apparent) {
      const long k = adjacentSignificantPoint(current_points, pair.current,
                                              visibleSide(previous_point.kind));
      if (k >= 0) v2.adjacent = current_points[static_cast<std::size_t>(k)].position.cast<double>();
    }
    const std::optional<Eigen::Vector2d> displacement = pairDisplacement(v1, v2);
    if (!displacement || current_point.object >= displacements_.size()) continue;
    ObjectDisplacement& object = displacements_[current_point.object];
    object.mean += *displacement;
    ++object.pairs;
    samples_.push_back(PairSample{current_point.object, !v1.apparent && !v2.apparent, *displacement});
    if (!v1.apparent && !v2.apparent) {
      object.real_mean += *displacement;
      ++object.real_pairs;
    }
    if (supports(previous_support, pair.previous, previous_point) &&
        supports(current_support, pair.current, current_point))
      ++object.supported_pairs;
  }
  for (ObjectDisplacement& object : displacements_) {  // eq. 15
    if (object.pairs > 0) object.mean /= static_cast<double>(object.pairs);
    if (object.real_pairs > 0) object.real_mean /= static_cast<double>(object.real_pairs);
  }
  // Medians: the samples grouped by object, real ones first.
  std::sort(samples_.begin(), samples_.end(), [](const PairSample& a, const PairSample& b) {
    return a.object != b.object ? a.object < b.object : a.real > b.real;
  });
  for (std::size_t first = 0; first < samples_.size();) {
    std::size_t last = first;
    while (last < samples_.size() && samples_[last].object == samples_[first].object) ++last;
    std::size_t end = first;
    while (end < last && samples_[end].real) ++end;
    if (end == first) end = last;  // no real pair: all of them
    for (int axis = 0; axis < 2; ++axis) {
      component_.clear();
      for (std::size_t k = first; k < end; ++k) component_.push_back(samples_[k].displacement[axis]);
      std::sort(component_.begin(), component_.end());
      const std::size_t n = component_.size();
      displacements_[samples_[first].object].robust[axis] =
          n % 2 ? component_[n / 2] : 0.5 * (component_[n / 2 - 1] + component_[n / 2]);
    }
    first = last;
  }
  return displacements_;
}

}  // namespace laser_moving_obstacles
