#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// One correspondence between a significant point of the previous scan and one of the current scan.
struct SignificantPointPair {
  std::uint32_t previous = 0;  ///< index into the previous scan's significant points
  std::uint32_t current = 0;   ///< index into the current scan's significant points
  float distance = 0.f;        ///< m, between the two, in the current sensor frame
};

/// Which of a current point's two nearest previous points may pair with it.
enum class PointRoles : std::uint8_t {
  /// Either (Fig. 21 as printed).
  Any,
  /// Only a point of the same role: an object's first end (lowest beam) with a first end, its last
  /// end with a last end, an inner corner or eccentric point with either of those. A leg 5 cm
  /// wide has its three points a few centimetres apart: a step of half that spacing pairs each
  /// with its neighbour otherwise, and the displacement shrinks towards zero.
  Same,
};

/// Pairs the significant points of two consecutive scans (paper, Fig. 21): a kd-tree over the
/// previous scan's points moved into the current sensor frame by the odometry; for each current
/// point its two nearest previous points (of those, only the ones of its role with PointRoles::Same:
/// a point whose two nearest are of other roles stays unpaired, rather than reach farther); the candidate
/// pairs sorted by distance and accepted greedily so that each point is used at most once. Buffers
/// (and the tree) are reused, so a steady stream of scans allocates nothing but the tree's node
/// pool.
class SignificantPointMatcher {
 public:
  SignificantPointMatcher();
  ~SignificantPointMatcher();
  SignificantPointMatcher(const SignificantPointMatcher&) = delete;
  SignificantPointMatcher& operator=(const SignificantPointMatcher&) = delete;

  /// `previous`: points in the previous sensor frame; `motion`: pose of the current sensor frame in
  /// the previous one; `gate_distance` (m): pairs farther apart are not formed. The result, sorted
  /// by distance, stays valid until the next call.
  const std::vector<SignificantPointPair>& match(const std::vector<SignificantPoint>& previous,
                                                 const Pose2& motion,
                                                 const std::vector<SignificantPoint>& current,
                                                 double gate_distance, PointRoles roles);

  /// The previous points of the last match(), in the current sensor frame (same order).
  const std::vector<Point2>& movedPrevious() const { return moved_previous_; }
  const std::vector<SignificantPointPair>& pairs() const { return pairs_; }

 private:
  struct KdTree;

  std::vector<Point2> moved_previous_;
  std::vector<SignificantPointPair> candidates_;
  std::vector<SignificantPointPair> pairs_;
  std::vector<std::uint8_t> previous_used_;
  std::vector<std::uint8_t> current_used_;
  std::unique_ptr<KdTree> tree_;
};

}  // namespace laser_moving_obstacles
