#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// The orthogonal projection of p onto the line through a and b (a when a == b).
Eigen::Vector2d projectOntoLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b);

/// One end of a pair of significant points, in the current sensor frame.
struct PairEnd {
  Eigen::Vector2d position;
  bool apparent = false;
  /// The next significant point on its object, on the side where an apparent partner's object is
  /// still visible; empty when there is none.
  std::optional<Eigen::Vector2d> adjacent;
};

/// m, displacement of a matched significant point from the previous scan (v1) to the current one
/// (v2), current sensor frame: eq. 11, v2 - v1, when both are real; else eq. 12 with o the
/// orthogonal projection of the apparent point onto its partner's outline (eqs. 13-14, Fig. 22;
/// docs/decisions/0009): v2 - o, or o - v1. Empty when the partner has no adjacent point (no line).
std::optional<Eigen::Vector2d> pairDisplacement(const PairEnd& v1, const PairEnd& v2);

/// The displacement of one current object between two scans (eq. 15), in the current sensor frame.
struct ObjectDisplacement {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();       ///< m, eq. 15 over all its pairs
  Eigen::Vector2d real_mean = Eigen::Vector2d::Zero();  ///< m, eq. 15 over its real-real pairs
  /// m, component-wise median over the real-real pairs (all pairs when none is real): a robust eq. 15.
  Eigen::Vector2d robust = Eigen::Vector2d::Zero();
  std::uint32_t pairs = 0;       ///< pairs with a displacement
  std::uint32_t real_pairs = 0;  ///< of which both points are real
  /// Of the pairs, those whose two points both support motion (MotionSupport); at least real_pairs.
  std::uint32_t supported_pairs = 0;
};

/// Displacements of every current object from the matched significant points (eqs. 11-15).
/// Reuses its buffers.
class DisplacementEstimator {
 public:
  /// One result per current object. `moved_previous`: `previous_points` in the current sensor frame;
  /// `*_support`: MotionSupport's flags (absent or of another size: only real points support motion).
  const std::vector<ObjectDisplacement>& estimate(const std::vector<SignificantPoint>& previous_points,
                                                  const std::vector<Point2>& moved_previous,
                                                  const ScanFeatures& current,
                                                  const std::vector<SignificantPointPair>& pairs,
                                                  const std::vector<std::uint8_t>* previous_support = nullptr,
                                                  const std::vector<std::uint8_t>* current_support = nullptr);
  const std::vector<ObjectDisplacement>& displacements() const { return displacements_; }

 private:
  struct PairSample {
    std::uint32_t object;
    bool real;
    Eigen::Vector2d displacement;
  };
  std::vector<ObjectDisplacement> displacements_;
  std::vector<PairSample> samples_;
  std::vector<double> component_;
};

}  // namespace laser_moving_obstacles
