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

/// The tracker classifies each object's motion with the shared rules.
using ObjectTrackerParams = MotionClassificationParams;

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
  /// m/s, speed over the last gait_cycle_duration (a window that may be shorter for a young
  /// track): of its summed displacements or of its centroid, whichever is smaller.
  double gait_speed = 0.0;
  /// s, covered by the displacements of gait_speed.
  double gait_duration = 0.0;
  /// m/s, gait_speed with the largest displacement of its window left out, if smaller: an object
  /// that moved by one jump (its outline changing as it comes into view) has none.
  double gait_steady_speed = 0.0;
  /// MOVING as a member of a MOVING group (GroupTracker), not by its own displacements.
  bool moving_with_group = false;
  /// Not yet MOVING, its centroid's own velocity corroborated its displacements this scan
  /// (MotionEstimate::centroid_corroborated): a small object moving steadily.
  bool centroid_corroborated = false;

  /// m, fixed frame: where it is `seconds` after this estimate, moving on at its velocity.
  Eigen::Vector2d expectedPosition(double seconds) const { return position + velocity * seconds; }
};

/// Keeps object identities across scans through matched significant points and classifies each
/// object as UNKNOWN, STATIC or MOVING from its displacements (eqs. 15-16).
///
/// A current object continues the track that most of its pairs point to. When a track's object
/// splits, the part with most pairs keeps the id and the others start new ids that inherit the
/// track's history (observations, first_seen, displacements), so a person whose legs separate is
/// still known to move. When objects merge, the merged object keeps the id with most pairs.
/// Objects without pairs start new tracks; tracks without a current object end. In the
/// rate-independent mode a MOVING track that ends is kept for lost_track_memory, and so is one too
/// young to be classified that moves fast all the while (movesFastWhileYoung of its steady
/// speed): a new object within lost_track_distance of where it is expected continues it (a leg
/// seen again after the other hid it), with the centroid's move over the gap as a displacement
/// that is not real. A track younger still is kept for half of min_observation_time when it may be
/// a swinging leg seen only in moments past the stance leg (mayBeLegSeenInMoments).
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
  /// The displacements of the track of current object `object` (an index into objects()) newer
  /// than `since` (s): how far its matched points moved, and in how many scans they were measured.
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
    /// s, stamp of the first scan of those since which its object has been seen intact: not cut
    /// by an edge of the scan (+inf while it is), nor merged with another object, whose history
    /// was then that of a part.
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
  /// Index into lost_tracks_ of the unused kept track expected nearest to `position` (fixed frame)
  /// at `stamp`, within lost_track_distance; -1 when none.
  long lostTrackNear(const Eigen::Vector2d& position, double stamp) const;
  /// Continues a kept track in `track` with an object now at `position`.
  void recoverLostTrack(std::size_t lost, const Eigen::Vector2d& position, double stamp, Track& track);
  /// Keeps the tracks that ended this scan and may continue (MOVING, or young and moving fast),
  /// and forgets those kept too long or recovered.
  void keepLostTracks(double stamp, const ScanFeatures& current);
  /// Whether `track`, which ended this scan too young for movesFastWhileYoung, may be the swinging
  /// leg of a person seen far away, whose stance leg hides it but for a scan or three at a time:
  /// two or more displacements, all real, faster than moving_speed together and longer than the
  /// noise of two positions, and ending next to a small object of `current` tracked for
  /// min_observation_time (the stance leg). Two displacements of a noisy outline are often fast
  /// and real too, hence every condition (docs/detection.md).
  bool mayBeLegSeenInMoments(const Track& track, double stamp, const ScanFeatures& current) const;
  /// `centroid_corroborates`: its object is small enough for the centroid to corroborate its
  /// motion (MotionHistory::classify).
  void classify(Track& track, double stamp, bool centroid_corroborates) const;

  ObjectTrackerParams params_;
  TrackIds ids_;
  std::vector<Track> tracks_;           ///< one per object of the previous scan, in its order
  std::vector<Track> next_tracks_;      ///< being built for the current scan
  std::vector<Track> lost_tracks_;      ///< MOVING tracks that ended lately
  std::vector<Track> next_lost_tracks_;
  std::vector<std::uint8_t> lost_recovered_;  ///< per lost track
  std::vector<Vote> votes_;
  std::vector<std::int32_t> object_track_;  ///< per current object: continued track, or -1
  std::vector<std::uint8_t> track_taken_;
  std::vector<std::uint8_t> reshaped_objects_;  ///< per current object: split or merged this scan
  std::vector<std::uint32_t> object_votes_;     ///< per current object: tracks it has pairs with
  std::vector<std::uint32_t> track_votes_;      ///< per previous track: objects it has pairs with
  std::vector<TrackedObject> objects_;
};

}  // namespace laser_moving_obstacles
