#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// Beams from which no beam of a scan is nearer than that (a point of no direction).
constexpr double kFarFromEveryBeam = 1e12;
/// What nearestBeam() returns then: it and its neighbours lie before the first beam.
constexpr long kNoNearBeam = -2;

/// The beam of `geometry` nearest in direction to `point` (sensor frame, m), as
/// lround((atan2(y, x) - angle_min) / angle_increment); kNoNearBeam for NaN or far off the scan.
long nearestBeam(const ScanGeometry& geometry, const Eigen::Vector2d& point);

/// An object entered space seen empty when `fraction` of its checked points (`min_checked` to
/// `max_checks`) lie where the newest scan more than `age` s older (at most `max_age`) and the one
/// before it saw through to beyond `tolerance` plus 3 sigmas (docs/decisions/0018).
struct FreeSpaceEntryCriteria {
  double age = 0.0;        ///< s
  double max_age = 0.0;    ///< s
  double tolerance = 0.0;  ///< m
  RangeNoiseModel noise;
  double fraction = 1.0;   ///< 0..1
  std::size_t min_checked = 1;
  std::size_t max_checks = 32;
};

/// Remembers the last scans in the fixed frame, to tell whether an object of the current scan lies
/// where an older scan saw a surface, or saw through (docs/decisions/0017 and 0018).
class StaticSurfaceCheck {
 public:
  /// Forgets every scan.
  void reset();

  /// Remembers a scan with the sensor's pose (fixed frame), forgetting all but one of the scans
  /// older than `keep` s before `stamp`.
  void remember(double stamp, const Pose2& sensor_pose, const ScanFeatures& features, double keep);

  /// Fraction of the object's points (at most `max_checks`) that the newest scan more than `age` s
  /// older saw at a surface within `tolerance` plus 3 sigmas (a beam without return saw the place
  /// free); empty when no scan is old enough or it saw none of those places (hidden, invalid).
  std::optional<double> fractionOnSurfaceSeenBefore(const ScanFeatures& features, const ScanObject& object,
                                                    const Pose2& sensor_pose, double stamp, double age,
                                                    double tolerance, const RangeNoiseModel& noise,
                                                    std::size_t max_checks = 32) const;

  /// s, stamp of the newest remembered scan more than `age` s older than `stamp` (the one
  /// freeSpaceEntryCheckedPoints compares with first); NaN when none is.
  double stampOlderThan(double stamp, double age) const;

  /// The object's points checked in finding that it entered space seen empty, 0 when it did not.
  std::size_t freeSpaceEntryCheckedPoints(const ScanFeatures& features, const ScanObject& object,
                                          const Pose2& sensor_pose, double stamp,
                                          const FreeSpaceEntryCriteria& criteria) const;

 private:
  struct RememberedScan {
    double stamp = 0.0;
    Pose2 sensor_pose;
    ScanGeometry geometry;
    // Per beam, as in ScanFeatures.
    std::vector<Point2> points;
    std::vector<BeamStatus> beam_status;
  };
  struct PlaceCounts {
    std::size_t checked = 0;  ///< points whose place the older scan saw (not hidden, valid beams)
    std::size_t surface = 0;  ///< of those, seen at a surface within the tolerance
    std::size_t free = 0;     ///< of those, seen empty: the beams near it returned from beyond it
  };
  /// The newest remembered scan more than `age` s older than `stamp`, or null.
  const RememberedScan* newestOlderThan(double stamp, double age) const;
  /// A remembered scan to compare with, the one before it (or null), and each from the current one.
  struct Comparison {
    const RememberedScan* older = nullptr;
    const RememberedScan* earlier = nullptr;
    Pose2 older_from_current, earlier_from_current;
  };
  /// Counts the places of the object's points (at most `max_checks`) as the older scan saw them;
  /// with `free_fraction_needed` >= 0 those both scans saw empty too, until that is out of reach.
  static PlaceCounts countPlaces(const Comparison& comparison, const ScanFeatures& features, const ScanObject& object,
                                 double tolerance, const RangeNoiseModel& noise, std::size_t max_checks,
                                 double free_fraction_needed);
  /// The comparison with `older` from `sensor_pose`, cached for the objects of one scan until the
  /// next remember().
  const Comparison& comparisonWith(const RememberedScan& older, const Pose2& sensor_pose) const;

  struct ComparisonCache {
    Pose2 sensor_pose;
    Comparison comparison;
  };
  mutable ComparisonCache comparison_cache_;
  std::vector<RememberedScan> scans_;  // ring buffer, oldest at head_
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace laser_moving_obstacles
