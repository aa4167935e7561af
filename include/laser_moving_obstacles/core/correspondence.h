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
  /// Only a point of the same role: first end with first end, last end with last end, an inner
  /// corner or eccentric point with either (docs/decisions/0008).
  Same,
};

/// Pairs the significant points of two consecutive scans (Fig. 21): each current point with its
/// two nearest previous points (moved by the odometry; PointRoles), accepted greedily by distance
/// so that each point is used once. Reuses its buffers and kd-tree.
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
