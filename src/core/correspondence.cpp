#include "laser_moving_obstacles/core/correspondence.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>

#include "laser_moving_obstacles/core/one_to_one_assignment.h"

namespace laser_moving_obstacles {

namespace {

/// nanoflann's dataset interface over a vector of 2D points.
struct PointCloudAdaptor {
  const std::vector<Point2>* points = nullptr;

  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t index, std::size_t dimension) const {
    return (*points)[index][static_cast<Eigen::Index>(dimension)];
  }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const {
    return false;
  }
};

// The constructor flags are the same in nanoflann 1.4 (Debian 12) and 1.7 (Debian 13); the search
// parameters of findNeighbors are SearchParams in 1.4 and SearchParameters (defaulted) from 1.5.
using KdTreeIndex = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointCloudAdaptor>, PointCloudAdaptor, 2, std::uint32_t>;

constexpr std::size_t kNeighbours = 2;  // Fig. 21: the two closest points

/// A nanoflann result set: the kNeighbours nearest points within the gate, nearest first. The
/// gate bounds the search from the start, so the tree's branches beyond it are never visited.
/// nanoflann 1.4 and 1.7 ask the same of it (worstDist, addPoint, full; 1.7 also sort).
class NearestWithinGate {
 public:
  using DistanceType = float;

  /// Points at up to `gate_squared` (m^2) count.
  explicit NearestWithinGate(float gate_squared)
      : bound_(std::nextafter(gate_squared, std::numeric_limits<float>::infinity())) {}

  std::size_t size() const { return count_; }
  bool full() const { return count_ == kNeighbours; }
  /// Only nearer points are offered (nanoflann keeps those strictly below it).
  DistanceType worstDist() const { return full() ? distances_[kNeighbours - 1] : bound_; }
  template <typename Index>
  bool addPoint(DistanceType distance, Index index) {
    if (!(distance < worstDist())) return true;
    std::size_t slot = count_ < kNeighbours ? count_++ : kNeighbours - 1;
    for (; slot > 0 && distances_[slot - 1] > distance; --slot) {
      distances_[slot] = distances_[slot - 1];
      indices_[slot] = indices_[slot - 1];
    }
    distances_[slot] = distance;
    indices_[slot] = static_cast<std::uint32_t>(index);
    return true;  // go on searching
  }
  void sort() {}  // kept in order
  std::uint32_t index(std::size_t k) const { return indices_[k]; }
  DistanceType distance(std::size_t k) const { return distances_[k]; }

 private:
  DistanceType bound_;
  std::size_t count_ = 0;
  std::uint32_t indices_[kNeighbours] = {};
  DistanceType distances_[kNeighbours] = {};
};

/// 0: an object's first end, 1: its last end, 2: a point inside its outline.
int roleOf(SignificantPointKind kind) {
  switch (kind) {
    case SignificantPointKind::FirstOutline:
      return 0;
    case SignificantPointKind::LastOutline:
      return 1;
    default:
      return 2;
  }
}

}  // namespace

struct SignificantPointMatcher::KdTree {
  explicit KdTree(const std::vector<Point2>* points)
      : adaptor{points},
        index(2, adaptor,
              nanoflann::KDTreeSingleIndexAdaptorParams(
                  10, nanoflann::KDTreeSingleIndexAdaptorFlags::SkipInitialBuildIndex)) {}
  PointCloudAdaptor adaptor;  // declared before index, which keeps a reference to it
  KdTreeIndex index;
};

SignificantPointMatcher::SignificantPointMatcher() = default;
SignificantPointMatcher::~SignificantPointMatcher() = default;

const std::vector<SignificantPointPair>& SignificantPointMatcher::match(
    const std::vector<SignificantPoint>& previous, const Pose2& motion,
    const std::vector<SignificantPoint>& current, double gate_distance, PointRoles roles) {
  assert(std::isfinite(gate_distance) && gate_distance >= 0.0);
  pairs_.clear();
  candidates_.clear();
  moved_previous_.resize(previous.size());
  // A previous point p (previous frame) is at motion^-1 * p in the current frame.
  const Pose2 previous_in_current = motion.inverse();
  for (std::size_t i = 0; i < previous.size(); ++i) {
    moved_previous_[i] = previous_in_current.transform(previous[i].position.cast<double>()).cast<float>();
  }
  if (previous.empty() || current.empty()) return pairs_;

  if (!tree_) tree_.reset(new KdTree(&moved_previous_));
  tree_->index.buildIndex();

  const float gate_squared = static_cast<float>(gate_distance * gate_distance);
  for (std::size_t c = 0; c < current.size(); ++c) {
    const Point2& query = current[c].position;
    NearestWithinGate nearest(gate_squared);
#if NANOFLANN_VERSION >= 0x150
    tree_->index.findNeighbors(nearest, query.data());
#else
    tree_->index.findNeighbors(nearest, query.data(), nanoflann::SearchParams());
#endif
    for (std::size_t k = 0; k < nearest.size(); ++k) {
      const std::uint32_t neighbour = nearest.index(k);
      if (roles == PointRoles::Same && roleOf(previous[neighbour].kind) != roleOf(current[c].kind)) continue;
      SignificantPointPair pair;
      pair.previous = neighbour;
      pair.current = static_cast<std::uint32_t>(c);
      pair.distance = std::sqrt(nearest.distance(k));
      candidates_.push_back(pair);
    }
  }

  // Shortest first; ties broken by indices so that the result does not depend on the sort.
  std::sort(candidates_.begin(), candidates_.end(),
            [](const SignificantPointPair& a, const SignificantPointPair& b) {
              if (a.distance != b.distance) return a.distance < b.distance;
              if (a.current != b.current) return a.current < b.current;
              return a.previous < b.previous;
            });
  assignOneToOne(
      candidates_, previous.size(), current.size(), previous_used_, current_used_,
      [](const SignificantPointPair& pair) { return pair.previous; },
      [](const SignificantPointPair& pair) { return pair.current; },
      [&](const SignificantPointPair& pair) { pairs_.push_back(pair); });
  return pairs_;
}

}  // namespace laser_moving_obstacles
