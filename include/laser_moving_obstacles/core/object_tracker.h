#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/correspondence.h"
#include "laser_moving_obstacles/core/displacement.h"
#include "laser_moving_obstacles/core/motion_classification.h"
#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/track_ids.h"

namespace laser_moving_obstacles {

/// An object of the current scan with its track.
struct TrackedObject {
  std::uint32_t id = 0;                  ///< stable while the object is tracked
  ObstacleState state = ObstacleState::Unknown;
  StateReason reason = StateReason::TooYoung;  ///< the main evidence for `state`
  float confidence = 0.f;                ///< 0..1, that the state is right
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, fixed frame: centroid of its beams
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, fixed frame
  Eigen::Matrix2d velocity_covariance = Eigen::Matrix2d::Zero();  ///< (m/s)^2
  std::uint32_t observations = 0;        ///< scans in which it was seen (dim(O) of eq. 16)
  double displacement = 0.0;             ///< m, norm of the displacement summed over the window
  double first_seen = 0.0;               ///< s, stamp of its first scan (or of the track it split from)
  std::uint32_t object = 0;              ///< index into the current ScanFeatures::objects
  /// Its latest displacement: measured in this scan when latest_sample.stamp is the scan's.
  DisplacementSample latest_sample;
  /// m/s, speed over the last gait_cycle_duration: of its displacements or centroid, the smaller.
  double gait_speed = 0.0;
  /// s, covered by the displacements of gait_speed.
  double gait_duration = 0.0;
  /// m/s, gait_speed without the largest displacement of its window, if smaller.
  double gait_steady_speed = 0.0;
  /// MOVING as a member of a MOVING group (GroupTracker), not by its own displacements.
  bool moving_with_group = false;
  /// Not yet MOVING, its centroid's own velocity corroborated its displacements this scan.
  bool centroid_corroborated = false;

  /// m, fixed frame: where it is `seconds` after this estimate, moving on at its velocity.
  Eigen::Vector2d expectedPosition(double seconds) const { return position + velocity * seconds; }
};

/// Keeps object identities across scans through matched significant points and classifies each
/// object's motion (eqs. 15-16). An object continues the track most of its pairs point to; split
/// parts start new ids with the track's history; tracks that end moving are kept for a moment
/// (docs/decisions/0015).
class ObjectTracker {
 public:
  explicit ObjectTracker(const MotionClassificationParams& params = MotionClassificationParams());

  const MotionClassificationParams& params() const { return params_; }
  void setParams(const MotionClassificationParams& params) { params_ = params; }

  /// One scan at `stamp` (s, increasing) from `sensor_pose` (fixed frame): `pairs` of
  /// `previous_points` with `current`'s, one displacement per current object. One result per
  /// current object, valid until the next call.
  const std::vector<TrackedObject>& update(double stamp, const Pose2& sensor_pose,
                                           const ScanFeatures& current,
                                           const std::vector<SignificantPoint>& previous_points,
                                           const std::vector<SignificantPointPair>& pairs,
                                           const std::vector<ObjectDisplacement>& displacements);

  const std::vector<TrackedObject>& objects() const { return objects_; }
  /// The displacements newer than `since` (s) of the track of current object `object` (of objects()).
  WindowMotion displacementsSince(std::uint32_t object, double since) const;
  /// Where its tracks' ids come from; other trackers of the same detector take theirs here too.
  TrackIds& ids() { return ids_; }
  /// Forgets every track (ids keep increasing).
  void reset();

 private:
  struct Track {
    TrackedObject object;
    double last_stamp = 0.0;
    MotionHistory history;
    /// s, since when its object has been seen intact: not cut by the scan's edge (+inf while it
    /// is), nor merged (docs/decisions/0013).
    double intact_since = -INFINITY;
    /// s, how long it is kept once it has ended (keepLostTracks).
    double lost_memory = 0.0;
  };
  struct Vote {
    std::uint32_t object = 0;  ///< current object
    std::uint32_t track = 0;   ///< index into tracks_
    std::uint32_t count = 0;   ///< pairs
  };

  void countVotes(const ScanFeatures& current, const std::vector<SignificantPoint>& previous_points,
                  const std::vector<SignificantPointPair>& pairs);
  /// object_track_ and track_taken_ from votes_: each track continues in at most one object and
  /// each object continues at most one track, most pairs first.
  void assignContinuations(std::size_t object_count);
  /// next_tracks_, one per current object: continued, split off (new id, the track's history),
  /// recovered from the lost ones (`recover_lost`), or new.
  void buildNextTracks(double stamp, const Pose2& sensor_pose, const ScanFeatures& current, bool recover_lost);
  /// reshaped_objects_: the objects that split or merged (pairs with more than one partner), or
  /// moved faster than max_object_speed (plus `position_noise`, m): their centroid jumps.
  void markReshapedObjects(double stamp, const std::vector<ObjectDisplacement>& displacements,
                           double position_noise);
  /// Adds the object's `displacement` (current sensor frame) to its track's history.
  void addDisplacement(Track& track, const ObjectDisplacement& displacement, double stamp,
                       const Pose2& sensor_pose);
  /// Moves `track` on to current object `object` from `previous_position`, and classifies it.
  void advanceTrack(Track& track, std::uint32_t object, bool has_history, const Eigen::Vector2d& previous_position,
                    double stamp, const Pose2& sensor_pose, const ScanFeatures& current, double position_noise);
  /// Index into lost_tracks_ of the unused kept track expected nearest to `position` (fixed frame)
  /// at `stamp`, within lost_track_distance; -1 when none.
  long lostTrackNear(const Eigen::Vector2d& position, double stamp) const;
  /// Continues a kept track in `track` with an object now at `position`.
  void recoverLostTrack(std::size_t lost, const Eigen::Vector2d& position, double stamp, Track& track);
  /// Keeps the tracks that ended this scan and may continue; forgets those kept too long or recovered.
  void keepLostTracks(double stamp, const ScanFeatures& current);
  /// Whether `track`, which ended too young for movesFastWhileYoung, may be a far person's swinging
  /// leg glimpsed beside the stance leg, a small object of `current` (docs/decisions/0015).
  bool mayBeSwingingLegBesideStanceLeg(const Track& track, double stamp, const ScanFeatures& current) const;
  /// `centroid_corroborates`: its object is small enough for its centroid to corroborate its motion.
  void classify(Track& track, double stamp, bool centroid_corroborates) const;

  MotionClassificationParams params_;
  TrackIds ids_;
  std::vector<Track> tracks_;           ///< one per object of the previous scan, in its order
  std::vector<Track> next_tracks_;      ///< being built for the current scan
  std::vector<Track> lost_tracks_;      ///< MOVING tracks that ended lately
  std::vector<Track> next_lost_tracks_;
  std::vector<std::uint8_t> lost_recovered_;  ///< per lost track
  std::vector<Vote> votes_;
  std::vector<std::int32_t> object_track_;  ///< per current object: continued track, or -1
  std::vector<std::uint8_t> object_continues_;  ///< per current object
  std::vector<std::uint8_t> track_taken_;
  std::vector<std::uint8_t> reshaped_objects_;  ///< per current object: split or merged this scan
  std::vector<std::uint32_t> object_votes_;     ///< per current object: tracks it has pairs with
  std::vector<std::uint32_t> track_votes_;      ///< per previous track: objects it has pairs with
  std::vector<TrackedObject> objects_;
};

}  // namespace laser_moving_obstacles
