#include "laser_moving_obstacles/core/correspondence.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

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

// knnSearch(query, k, indices, squared distances) and the constructor flags are the same in
// nanoflann 1.4 (Debian 12) and 1.7 (Debian 13); only SearchParams/SearchParameters differ, which
// this file does not use.
using KdTreeIndex = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointCloudAdaptor>, PointCloudAdaptor, 2, std::uint32_t>;

constexpr std::size_t kNeighbours = 2;  // Fig. 21: the two closest points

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
  std::uint32_t neighbour_index[kNeighbours];
  float neighbour_distance_squared[kNeighbours];
  for (std::size_t c = 0; c < current.size(); ++c) {
    const Point2& query = current[c].position;
    const std::size_t found = tree_->index.knnSearch(query.data(), kNeighbours, neighbour_index,
                                                     neighbour_distance_squared);
    for (std::size_t k = 0; k < found; ++k) {
      if (!(neighbour_distance_squared[k] <= gate_squared)) continue;
      if (roles == PointRoles::Same && roleOf(previous[neighbour_index[k]].kind) != roleOf(current[c].kind))
        continue;
      SignificantPointPair pair;
      pair.previous = neighbour_index[k];
      pair.current = static_cast<std::uint32_t>(c);
      pair.distance = std::sqrt(neighbour_distance_squared[k]);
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
  previous_used_.assign(previous.size(), 0);
  current_used_.assign(current.size(), 0);
  for (const SignificantPointPair& candidate : candidates_) {
    if (previous_used_[candidate.previous] || current_used_[candidate.current]) continue;
    previous_used_[candidate.previous] = 1;
    current_used_[candidate.current] = 1;
    pairs_.push_back(candidate);
  }
  return pairs_;
}

}  // namespace laser_moving_obstacles
