#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/group_tracker.h"
#include "laser_moving_obstacles/core/hidden_obstacles.h"
#include "laser_moving_obstacles/core/laser_odometry.h"
#include "laser_moving_obstacles/core/motion_support.h"
#include "laser_moving_obstacles/core/moving_confirmation.h"
#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/static_surface_check.h"
#include "laser_moving_obstacles/core/tracked_people.h"

namespace laser_moving_obstacles {

struct MotionDetectorParams {
  LaserOdometryParams odometry;
  MotionClassificationParams tracker;
  GroupTrackerParams groups;
  HiddenObstacleParams hidden;
  /// m, significant points farther apart (plus tracker.max_object_speed x scan interval) are not paired.
  double match_distance = 0.15;
  /// m, the gate never exceeds this, however long the interval.
  double max_match_distance = 1.0;
  /// s, a longer gap between scans restarts tracking (the odometry goes on).
  double max_scan_interval = 5.0;
  /// A MOVING object (default mode) is STATIC while this much of it lies on a surface an earlier
  /// scan saw (StaticSurfaceCheck, docs/decisions/0017).
  double static_surface_fraction = 0.5;
  /// m, how far from the earlier surface a point may be and still be on it (plus 3 sigmas).
  double static_surface_tolerance = 0.03;
  /// An object not MOVING is MOVING (default mode) when this much of it lies where two earlier scans
  /// saw through (FreeSpaceEntryCriteria, docs/decisions/0018); above 1: never.
  double free_space_entry_fraction = 0.75;
  /// s, how much earlier that scan is; the object's track must be older.
  double free_space_entry_age = 0.1;
  /// s, an object, or a person made of one object, is reported MOVING once its track has been
  /// MOVING this long: the next scan of a scanner up to 40 Hz (MovingConfirmation,
  /// docs/decisions/0043; 0: at once).
  double moving_confirmation_time = 0.025;
  /// The scanner's range noise, the perception's (set by the pipeline, not a parameter of its own).
  RangeNoiseModel range_noise;
};

/// Why the pipeline restarted on a scan.
enum class DetectorReset : std::uint8_t {
  None,
  FirstScan,
  TimeWentBackwards,  ///< a bag looping, or a clock reset: odometry and tracks restart
  LongGap,            ///< more than max_scan_interval since the previous scan: tracks restart
};

/// s, wall-clock time spent in each stage of one scan.
struct StageTimings {
  double odometry = 0.0;
  double correspondence = 0.0;
  double displacement = 0.0;
  double tracking = 0.0;
  double total() const { return odometry + correspondence + displacement + tracking; }
};

struct DetectionResult {
  double stamp = 0.0;                     ///< s, of the scan
  OdometryEstimate odometry;              ///< pose of the scan's frame in the odometry frame
  std::vector<TrackedObject> objects;     ///< one per object of the scan, in object order
  /// MOVING objects of earlier scans that this scan does not show (HiddenObstacles; default rule).
  std::vector<TrackedObject> hidden_objects;
  /// People, each one obstacle instead of its parts (default rule only).
  std::vector<TrackedPerson> people;
  std::vector<std::uint32_t> moving_beams;  ///< beams on MOVING objects and people, ascending
  StageTimings timings;
  DetectorReset reset = DetectorReset::None;
  /// True when the scan had the previous scan's stamp: it was ignored, the rest is unchanged.
  bool skipped = false;

  /// MOVING obstacles the scan shows: objects that are no person's part, people with a part in it.
  std::size_t visibleMovingObstacles() const;
};

/// The second half of the paper for one scan's ScanFeatures: laser odometry, correspondence of
/// significant points (Fig. 21), displacements (eqs. 11-15), tracking and classification (eq. 16).
class MotionDetector {
 public:
  explicit MotionDetector(const MotionDetectorParams& params = MotionDetectorParams());

  const MotionDetectorParams& params() const { return params_; }
  void setParams(const MotionDetectorParams& params);

  /// One scan at `stamp` (s); `prior_motion`: the wheels' motion since the previous scan (previous
  /// sensor frame). Valid until the next call.
  const DetectionResult& process(const ScanFeatures& features, double stamp,
                                 const std::optional<Pose2>& prior_motion = std::nullopt);

  const DetectionResult& result() const { return result_; }
  const std::vector<SignificantPointPair>& pairs() const { return matcher_.pairs(); }
  /// Forgets odometry and tracks; the next scan starts at the origin.
  void reset();

 private:
  /// Reports STATIC the MOVING objects (by their own displacements, or members raised by their
  /// group: `group_members`) that lie where earlier scans saw a surface.
  void checkStaticSurfaces(const ScanFeatures& features, double stamp, bool group_members);
  /// Reports MOVING the objects not MOVING whose tracks entered space an earlier scan saw empty.
  void reportFreeSpaceEntries(const ScanFeatures& features, double stamp);
  /// Forgets tracks, groups and the scans kept for comparison; the odometry goes on.
  void forgetTracks();
  /// Restarts on the first scan, when time went backwards or after a long gap; says which.
  DetectorReset restartIfNeeded(double stamp);
  /// The evidence of the default rule after the tracks' classification: free-space entries, static
  /// surfaces, groups, hidden objects, people and the confirmation of motion.
  void addEvidence(const ScanFeatures& features, double stamp);
  /// result_.moving_beams: the beams of the MOVING objects and of the parts of MOVING people.
  void collectMovingBeams(const ScanFeatures& features);

  MotionDetectorParams params_;
  LaserOdometry odometry_;
  SignificantPointMatcher matcher_;
  MotionSupport motion_support_;
  DisplacementEstimator displacement_;
  ObjectTracker tracker_;
  GroupTracker groups_;
  StaticSurfaceCheck static_surfaces_;
  HiddenObstacles hidden_;
  MovingConfirmation confirmation_;
  DetectionResult result_;
  std::vector<SignificantPoint> previous_points_;
  // Ids of the tracks that entered space seen empty in this scan and in the one before.
  std::vector<std::uint32_t> free_space_entries_, previous_free_space_entries_;
  /// Tracks reported MOVING by entering space seen empty, in this and the previous scan, and when.
  struct ReportedEntry {
    std::uint32_t id;
    double since;
  };
  std::vector<ReportedEntry> reported_entries_, previous_reported_entries_;
  Pose2 previous_pose_;
  double previous_stamp_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace laser_moving_obstacles
