#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// As laser_moving_obstacles/MovingObstacle: UNKNOWN = 0, STATIC = 1, MOVING = 2.
enum class ObstacleState : std::uint8_t { Unknown = 0, Static = 1, Moving = 2 };

/// How an object is declared moving.
enum class ClassificationMode : std::uint8_t {
  /// Windows in seconds, thresholds in m/s: the same parameters at any scan rate. Motion must be
  /// supported by real significant points, so the shadow an occluder casts is never MOVING.
  RateIndependent,
  /// Eq. 16 as printed: at least `paper_min_observations` observations and a displacement summed
  /// over the last `paper_window_scans` scans above `paper_displacement_threshold`.
  PaperFaithful,
};

struct ObjectTrackerParams {
  ClassificationMode mode = ClassificationMode::RateIndependent;

  // Eq. 16 (paper-faithful mode).
  int paper_min_observations = 5;             ///< dim(O) >= 5
  int paper_window_scans = 10;                ///< at most 10 consecutive measurements
  double paper_displacement_threshold = 0.2;  ///< m, t

  // Rate-independent mode.
  double window_duration = 0.5;        ///< s, displacements older than this are forgotten
  double min_observation_time = 0.2;   ///< s, an object tracked for less is UNKNOWN
  double moving_speed = 0.3;           ///< m/s, an object faster than this becomes MOVING
  double static_speed_ratio = 0.6;     ///< a MOVING object becomes STATIC below ratio * moving_speed
  double min_speed_significance = 3.0; ///< speed / its standard deviation needed to become MOVING
  /// Fraction of the window's displacements that must come from real-real pairs for MOVING.
  double min_real_fraction = 0.5;
  /// m, standard deviation of an object's position from one scan (floor of the velocity
  /// covariance; displacements are differences of positions).
  double position_sigma = 0.02;
};

/// An object of the current scan with its track.
struct TrackedObject {
  std::uint32_t id = 0;                  ///< stable while the object is tracked
  ObstacleState state = ObstacleState::Unknown;
  float confidence = 0.f;                ///< 0..1, that the state is right
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, fixed frame: centroid of its beams
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, fixed frame
  Eigen::Matrix2d velocity_covariance = Eigen::Matrix2d::Zero();  ///< (m/s)^2
  std::uint32_t observations = 0;        ///< scans in which it was seen (dim(O) of eq. 16)
  double displacement = 0.0;             ///< m, norm of the displacement summed over the window
  double first_seen = 0.0;               ///< s, stamp of its first scan (or of the track it split from)
  std::uint32_t object = 0;              ///< index into the current ScanFeatures::objects
};

/// Keeps object identities across scans through matched significant points and classifies each
/// object as UNKNOWN, STATIC or MOVING from its displacements (eqs. 15-16).
///
/// A current object continues the track that most of its pairs point to. When a track's object
/// splits, the part with most pairs keeps the id and the others start new ids that inherit the
/// track's history (observations, first_seen, displacements), so a person whose legs separate is
/// still known to move. When objects merge, the merged object keeps the id with most pairs.
/// Objects without pairs start new tracks; tracks without a current object end.
class ObjectTracker {
 public:
  explicit ObjectTracker(const ObjectTrackerParams& params = ObjectTrackerParams());

  const ObjectTrackerParams& params() const { return params_; }
  void setParams(const ObjectTrackerParams& params) { params_ = params; }

  /// One scan. `stamp` in s (increasing), `sensor_pose` the pose of the scan's frame in the fixed
  /// frame; `previous_points` the previous scan's significant points, `pairs` their matches with
  /// `current`'s, `displacements` one per current object (current sensor frame). The result holds
  /// one entry per current object, in object order, valid until the next call.
  const std::vector<TrackedObject>& update(double stamp, const Pose2& sensor_pose,
                                           const ScanFeatures& current,
                                           const std::vector<SignificantPoint>& previous_points,
                                           const std::vector<SignificantPointPair>& pairs,
                                           const std::vector<ObjectDisplacement>& displacements);

  const std::vector<TrackedObject>& objects() const { return objects_; }
  /// Forgets every track (ids keep increasing).
  void reset();

 private:
  struct DisplacementSample {
    double stamp = 0.0;
    double duration = 0.0;  ///< s since the previous scan of the track
    Eigen::Vector2d displacement = Eigen::Vector2d::Zero();  ///< m, fixed frame
    bool real = false;      ///< from real-real pairs
    /// m, fixed frame: the object's centroid in the track's previous scan.
    Eigen::Vector2d start_position = Eigen::Vector2d::Zero();
  };
  struct Track {
    TrackedObject object;
    double last_stamp = 0.0;
    std::vector<DisplacementSample> samples;  ///< oldest first
  };
  struct Vote {
    std::uint32_t object = 0;  ///< current object
    std::uint32_t track = 0;   ///< index into tracks_
    std::uint32_t count = 0;   ///< pairs
  };

  void countVotes(const ScanFeatures& current, const std::vector<SignificantPoint>& previous_points,
                  const std::vector<SignificantPointPair>& pairs);
  void addSample(Track& track, double stamp, const Eigen::Vector2d& displacement, bool real) const;
  /// m/s, speed of the object's centroid over the samples of the window.
  static double centroidSpeed(const Track& track, double duration);
  /// Drops the samples that have left the window (time or scan count, by mode).
  void expireSamples(Track& track, double stamp) const;
  void classify(Track& track, double stamp) const;

  ObjectTrackerParams params_;
  std::uint32_t next_id_ = 1;
  std::vector<Track> tracks_;           ///< one per object of the previous scan, in its order
  std::vector<Track> next_tracks_;      ///< being built for the current scan
  std::vector<Vote> votes_;
  std::vector<std::int32_t> object_track_;  ///< per current object: continued track, or -1
  std::vector<std::uint8_t> track_taken_;
  std::vector<std::uint8_t> reshaped_objects_;  ///< per current object: split or merged this scan
  std::vector<TrackedObject> objects_;
};

}  // namespace laser_moving_obstacles
