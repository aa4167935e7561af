#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/motion_classification.h"
#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/track_ids.h"

namespace laser_moving_obstacles {

struct GroupTrackerParams {
  bool enabled = true;
  /// m, objects larger than this (bounding box diagonal of their beams) are never grouped: a leg,
  /// or two legs seen as one object, is smaller.
  double member_max_extent = 0.45;
  /// m, small objects whose centroids are nearer than this belong to one group.
  double link_distance = 0.5;
  /// m, a group whose members' centroids spread wider than this is not one person: its members
  /// are left to their own tracks.
  double max_span = 0.8;
  /// m, a group continues the previous group whose predicted position is nearest, within this. A
  /// group's mean position jumps by up to a stride when one leg hides behind the other and comes
  /// back: two legs a stride apart, then one of them.
  double association_distance = 0.6;
  /// s, a group seen no more is kept this long, moving on at its velocity, for a group that
  /// appears where it is expected to continue it; and a MOVING group stays so this long on
  /// members too young to tell whether they move.
  double memory = 0.3;
};

/// A group of the current scan.
struct ObjectGroup {
  std::uint32_t id = 0;
  std::vector<std::uint32_t> members;  ///< indices into the scan's TrackedObjects
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, fixed frame: mean of the members
  MotionEstimate motion;
  /// Every member has stood still over half a gait cycle or more: a person standing, or pieces of
  /// a wall.
  bool all_still = false;
};

/// A group track that has been MOVING: a person (or anything that moves in parts close together).
/// It is published as one obstacle made of its parts (see assemblePeople).
struct PersonTrack {
  std::uint32_t id = 0;      ///< from the detector's TrackIds, taken when it first moved
  MotionEstimate motion;     ///< the group's
  std::uint32_t observations = 0;  ///< scans in which the group was seen
  double first_seen = 0.0;         ///< s
  /// Indices into the scan's TrackedObjects of the members that are its parts (empty while it is
  /// not in this scan). A member that stood still while the group moved (a chair leg the person
  /// passes) is an object of its own.
  std::vector<std::uint32_t> parts;
  /// Ids of the objects that have been its parts within the last gait cycle, ascending: a leg
  /// hidden for a moment is still the person's (HiddenObstacles reports it).
  std::vector<std::uint32_t> part_ids;
};

/// Small objects close together move as one: the two legs of a walking person. Tracked leg by
/// leg, the leg that stands while the other swings is rightly static, a leg hidden behind the
/// other ends its track and starts a new one when it reappears, so a person would be MOVING only
/// part of the time. A group track follows the person through those changes: each scan in which
/// every member's displacement was measured, its displacement is their mean (the midpoint of the
/// legs), its
/// motion is classified by the same rules as an object's (except that a group of two or more
/// needs no real displacements: legs hide each other's ends), and while it is MOVING every member
/// that has itself moved over the last gait cycle is MOVING too, with the group's velocity.
///
/// A group only becomes MOVING while one of its members is MOVING by its own track, or passes the
/// MOVING test on its own displacements while a member has travelled faster than moving_speed
/// over at least half of min_observation_time by its own track, so grouping never makes anything move
/// that its own track does not show moving; an object that stood still over the whole gait cycle
/// (a chair leg the person passes) is never carried along.
class GroupTracker {
 public:
  explicit GroupTracker(const GroupTrackerParams& params = GroupTrackerParams()) : params_(params) {}

  const GroupTrackerParams& params() const { return params_; }
  void setParams(const GroupTrackerParams& params) { params_ = params; }

  /// One scan: groups the small objects of `objects` (the ObjectTracker's result for `features`,
  /// in object order) and raises members of MOVING groups to MOVING. `motion` holds the
  /// classification rules. Does nothing in the paper-faithful mode or when disabled.
  /// Person ids are taken from `ids`, those of the tracker that made `objects`.
  void update(double stamp, const ScanFeatures& features, const MotionClassificationParams& motion,
              std::vector<TrackedObject>& objects, TrackIds& ids);

  const std::vector<ObjectGroup>& groups() const { return groups_; }
  /// The groups of this scan, and those lost within the memory, that are people.
  const std::vector<PersonTrack>& people() const { return people_; }
  /// Forgets every group (ids keep increasing).
  void reset();

 private:
  struct GroupTrack {
    ObjectGroup group;
    std::vector<std::uint32_t> member_ids;  ///< object ids, ascending
    double first_seen = 0.0;
    double last_stamp = 0.0;
    /// s, when a member last moved by its own track (MOVING, or over the gait cycle).
    double last_supported = 0.0;
    /// s, when it last held two members that had moved by their own tracks: a person's two legs.
    double last_pair = -INFINITY;
    std::uint32_t observations = 0;
    MotionHistory history;
    /// Its person while it is one (id 0 before); parts, position and part ids as last seen.
    PersonTrack person;
    std::vector<double> part_last_seen;  ///< s, per person.part_ids
  };
  struct Candidate {
    std::uint32_t group = 0;  ///< current group
    std::uint32_t track = 0;  ///< index into tracks_
    double distance = 0.0;    ///< m
  };

  void formGroups(const ScanFeatures& features, const MotionClassificationParams& motion,
                  const std::vector<TrackedObject>& objects);
  void associate(double stamp, const std::vector<TrackedObject>& objects);
  /// Whether one of `group`'s members (indices into `objects`) was a member of `track`.
  static bool sharesMember(const GroupTrack& track, const ObjectGroup& group,
                           const std::vector<TrackedObject>& objects);
  /// Adds the scan to a continued or new track whose group now stands at group.position and
  /// stood at `previous_position` (unused for a new track), classifies it and raises its members.
  void advance(GroupTrack& track, const Eigen::Vector2d& previous_position, double stamp,
               const MotionClassificationParams& motion, std::vector<TrackedObject>& objects);
  /// Makes a track that moved a person and finds its parts among its members.
  static void findParts(GroupTrack& track, double stamp, const MotionClassificationParams& motion,
                        const std::vector<TrackedObject>& objects, TrackIds& ids);
  /// Adds `id` as a part seen at `stamp`, or refreshes it.
  static void recordPart(GroupTrack& track, std::uint32_t id, double stamp);

  GroupTrackerParams params_;
  std::uint32_t next_id_ = 1;
  std::vector<GroupTrack> tracks_;       ///< the previous scan's groups, then those lost lately
  std::vector<GroupTrack> next_tracks_;
  std::vector<ObjectGroup> groups_;
  std::vector<PersonTrack> people_;
  std::vector<std::int32_t> group_track_;  ///< per current group: continued track, or -1
  std::vector<std::uint8_t> track_continued_;  ///< per track
  std::vector<std::uint32_t> parent_;      ///< union-find over objects
  std::vector<std::int32_t> root_group_;   ///< per object: the group of its root, or -1
  std::vector<std::uint32_t> member_ids_;  ///< the current group's object ids, being sorted
  std::vector<std::uint32_t> small_objects_;
  std::vector<Candidate> candidates_;
};

}  // namespace laser_moving_obstacles
