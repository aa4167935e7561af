#include "laser_moving_obstacles/core/leg_end_search.h"

#include <algorithm>
#include <cmath>

namespace laser_moving_obstacles {

void LegEndSearch::reset(const Point2* points, const std::uint32_t* vertices, std::size_t count,
                         float min_leg_squared) {
  points_ = points;
  vertices_ = vertices;
  count_ = count;
  min_leg_squared_ = min_leg_squared;
  built_ = false;
}

std::size_t LegEndSearch::searchBackward(std::size_t start, std::size_t i) {
  const std::size_t found = search(start, i, -1);
  return found == kNone ? 0 : found;
}

std::size_t LegEndSearch::searchForward(std::size_t start, std::size_t i) {
  const std::size_t found = search(start, i, +1);
  return found == kNone ? count_ - 1 : found;
}

void LegEndSearch::build() {
  leaves_ = 1;
  while (leaves_ < count_) leaves_ *= 2;
  boxes_.resize(2 * leaves_);
  // The leaves, then each parent from its children; unused leaves repeat the last vertex, which
  // changes no box.
  for (std::size_t k = 0; k < leaves_; ++k) {
    const Point2& p = at(std::min(k, count_ - 1));
    boxes_[leaves_ + k] = Box{p.x(), p.y(), p.x(), p.y()};
  }
  for (std::size_t node = leaves_ - 1; node >= 1; --node) {
    const Box &a = boxes_[2 * node], &b = boxes_[2 * node + 1];
    boxes_[node] = Box{std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
                       std::max(a.max_y, b.max_y)};
  }
  built_ = true;
}

// The farthest corner of the box from `here`, in the same float operations as near(): rounding is
// monotonic, so no vertex inside the box has a larger squared distance than that corner.
bool LegEndSearch::allNear(std::size_t node, const Point2& here) const {
  const Box& box = boxes_[node];
  const float dx = std::max(std::fabs(box.min_x - here.x()), std::fabs(box.max_x - here.x()));
  const float dy = std::max(std::fabs(box.min_y - here.y()), std::fabs(box.max_y - here.y()));
  return Point2(dx, dy).squaredNorm() < min_leg_squared_;
}

// Bottom-up from the leaf of `start`: each subtree next in `direction` is skipped whole when all
// its vertices are near, so the search costs the logarithm of how far the leg reaches.
std::size_t LegEndSearch::search(std::size_t start, std::size_t i, int direction) {
  if (!built_) build();
  const Point2& here = at(i);
  std::size_t node = leaves_ + start;
  while (true) {
    if (!allNear(node, here)) {
      const std::size_t found = descend(node, i, direction);
      if (found != kNone) return found;
    }
    // On to the subtree beside this one in `direction`: climb while there is none beside it.
    while (node > 1 && (direction < 0 ? node % 2 == 0 : node % 2 == 1)) node /= 2;
    if (node <= 1) return kNone;
    node = direction < 0 ? node - 1 : node + 1;
  }
}

// The vertex of the subtree `node` at least mLen from vertex i that is nearest to i along the
// polyline (its last one when searching backwards), or kNone.
std::size_t LegEndSearch::descend(std::size_t node, std::size_t i, int direction) const {
  if (node >= leaves_) {
    const std::size_t k = node - leaves_;
    return k < count_ && !near(k, i) ? k : kNone;
  }
  // Towards i first: the child next to where the search came from.
  const std::size_t first = direction < 0 ? 2 * node + 1 : 2 * node;
  const std::size_t second = direction < 0 ? 2 * node : 2 * node + 1;
  const Point2& here = at(i);
  if (!allNear(first, here)) {
    const std::size_t found = descend(first, i, direction);
    if (found != kNone) return found;
  }
  return allNear(second, here) ? kNone : descend(second, i, direction);
}

}  // namespace laser_moving_obstacles
