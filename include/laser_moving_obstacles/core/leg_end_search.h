#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// Where the legs of a polyline's vertices end (eq. 9): the nearest earlier and later vertex at
/// least mLen away, by a short walk and then a tree of bounding boxes (O(n log n), same results).
class LegEndSearch {
 public:
  /// The polyline of `count` vertices, `points[vertices[k]]` the k-th, and mLen squared (m^2, float).
  void reset(const Point2* points, const std::uint32_t* vertices, std::size_t count, float min_leg_squared);

  /// The largest k <= i whose vertex is at least mLen from vertex i, or 0 when there is none.
  std::size_t backward(std::size_t i) {
    const Point2& here = at(i);
    const std::size_t walk_stop = i > kWalkedVertices ? i - kWalkedVertices : 0;
    for (std::size_t k = i;; --k) {
      if (!nearTo(k, here)) return k;
      if (k == 0) return 0;
      if (k == walk_stop) return searchBackward(k - 1, i);
    }
  }
  /// The smallest k >= i whose vertex is at least mLen from vertex i, or count - 1 when none.
  std::size_t forward(std::size_t i) {
    const Point2& here = at(i);
    const std::size_t walk_stop = i + kWalkedVertices;
    for (std::size_t k = i;; ++k) {
      if (!nearTo(k, here)) return k;
      if (k + 1 == count_) return k;
      if (k == walk_stop) return searchForward(k + 1, i);
    }
  }

  /// Whether vertex k is nearer than mLen to vertex i: the walk's test.
  bool near(std::size_t k, std::size_t i) const { return nearTo(k, at(i)); }

 private:
  struct Box {
    float min_x, min_y, max_x, max_y;
  };
  const Point2& at(std::size_t k) const { return points_[vertices_[k]]; }
  bool nearTo(std::size_t k, const Point2& here) const { return (at(k) - here).squaredNorm() < min_leg_squared_; }
  /// Vertices walked one by one before the tree is used: legs of ordinary scans end within them.
  static constexpr std::size_t kWalkedVertices = 24;
  /// backward() and forward() beyond the walk, from vertex `start` on.
  std::size_t searchBackward(std::size_t start, std::size_t i);
  std::size_t searchForward(std::size_t start, std::size_t i);
  void build();
  /// Whether every vertex under tree node `node` is nearer than mLen to `here`.
  bool allNear(std::size_t node, const Point2& here) const;
  /// The vertex from `start` on in `direction` (-1 or +1) at least mLen from vertex i, or kNone.
  std::size_t search(std::size_t start, std::size_t i, int direction);
  std::size_t descend(std::size_t node, std::size_t i, int direction) const;

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const Point2* points_ = nullptr;
  const std::uint32_t* vertices_ = nullptr;
  std::size_t count_ = 0;
  float min_leg_squared_ = 0.f;
  std::size_t leaves_ = 0;  // leaves of the tree: count_ rounded up to a power of two
  std::vector<Box> boxes_;  // the tree, node 1 the root, children 2n and 2n + 1; built on first need
  bool built_ = false;
};

}  // namespace laser_moving_obstacles
