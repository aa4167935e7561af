#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// Beams from which no beam of a scan is nearer than that (a point of no direction).
constexpr double kFarFromEveryBeam = 1e12;
/// What nearestBeam() returns then: it and its neighbours lie before the first beam.
constexpr long kNoNearBeam = -2;

/// The beam of `geometry` whose direction is nearest to that of `point` (its sensor frame, m):
/// lround((atan2(y, x) - angle_min) / angle_increment), without working out the arc tangent to
/// full precision but where the point lies within a hair of the bisector of two beams;
/// kNoNearBeam for a point of NaN coordinates or more than kFarFromEveryBeam beams away.
long nearestBeam(const ScanGeometry& geometry, const Eigen::Vector2d& point);

/// Remembers the last scans, placed in the fixed frame, to tell whether an object of the current
/// scan lies where a surface was already seen some time ago. An object whose significant points
/// drift while its surface stays put (a wall whose visible end slides as the robot drives, a dark
/// surface whose returns come and go) is static there; a person who walks has left the places
/// where the older scan saw them. This is the free-space view of motion that the significant
/// points alone cannot give.
class StaticSurfaceCheck {
 public:
  /// Forgets every scan.
  void reset();

  /// Remembers a scan (its range per beam, +inf where a beam returned nothing, and its geometry)
  /// with the sensor's pose in the fixed frame; scans older than `keep` seconds before `stamp`
  /// are forgotten.
  void remember(double stamp, const Pose2& sensor_pose, const ScanFeatures& features, double keep);

  /// Fraction of the object's points (of the current scan, seen from `sensor_pose`) that the
  /// newest remembered scan more than `age` seconds older than `stamp` (beyond the tolerance of
  /// durations.h, so the same scan whatever the clock reads) saw at the same place,
  /// within `tolerance` metres plus 3 sigmas of the difference of two ranges. At most
  /// `max_checks` points are checked. A beam of the older scan that returned nothing saw the
  /// place free, up to its range_max. Returns a negative value when no remembered scan is old
  /// enough or the older scan saw none of those places (occluded, invalid beams, out of its view).
  double seenBeforeFraction(const ScanFeatures& features, const ScanObject& object, const Pose2& sensor_pose,
                            double stamp, double age, double tolerance, const RangeNoiseModel& noise,
                            std::size_t max_checks = 32) const;

  /// Whether at least `fraction` (0..1) of the object's checked points (as for
  /// seenBeforeFraction, with at least `min_checked` of them) lie where that older scan and the
  /// one before it both saw empty: of each scan's beams passing within `tolerance` of the point,
  /// every one that returned (and at least one) returned from farther than the point by more
  /// than `tolerance` plus 3 sigmas of the difference of two ranges. Something there now entered
  /// space that was seen empty. Two scans, because one may miss a thin object whole (every beam
  /// beside it, or a mixed pixel). A beam that returned nothing tells nothing either way (a dark
  /// surface, or one seen at a grazing angle, returns nothing until it is seen). False too when
  /// no remembered scan is old enough or none is older than it, or when the older scan is older
  /// than `max_age` seconds (the odometry between far-apart scans errs by more than the tolerance).
  /// Returns how many points were checked when it did, else 0.
  /// s, stamp of the newest remembered scan more than `age` seconds older than `stamp` (the one
  /// enteredSpaceSeenEmpty compares with first); NaN when none is.
  double stampOlderThan(double stamp, double age) const;

  std::size_t enteredSpaceSeenEmpty(const ScanFeatures& features, const ScanObject& object, const Pose2& sensor_pose,
                                    double stamp, double age, double max_age, double tolerance,
                                    const RangeNoiseModel& noise, double fraction, std::size_t min_checked,
                                    std::size_t max_checks = 32) const;

 private:
  struct RememberedScan {
    double stamp = 0.0;
    Pose2 sensor_pose;
    ScanGeometry geometry;
    // Per beam, as in ScanFeatures (copied whole: a range is only worked out where it is checked).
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
  /// A remembered scan to compare with, the scan remembered just before it (null if none), and
  /// the sensor frame of each from the current one.
  struct Comparison {
    const RememberedScan* older = nullptr;
    const RememberedScan* earlier = nullptr;
    Pose2 older_from_current, earlier_from_current;
  };
  /// Counts the places of the object's points (at most `max_checks`) as the older scan saw them.
  /// Free places are counted when `free_fraction_needed` >= 0 (then `comparison.earlier` must be
  /// set): places both scans saw empty. The count stops as soon as their fraction can no longer
  /// reach it.
  static PlaceCounts countPlaces(const Comparison& comparison, const ScanFeatures& features, const ScanObject& object,
                                 double tolerance, const RangeNoiseModel& noise, std::size_t max_checks,
                                 double free_fraction_needed);
  /// The comparison with `older` from `sensor_pose`, worked out once for all the objects of a scan
  /// (the checks of one scan share the older scan and the sensor pose). Remembering a scan
  /// forgets it, as the remembered scans move.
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
