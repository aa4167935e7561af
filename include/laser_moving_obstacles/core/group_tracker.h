#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/motion_classification.h"
#include "laser_moving_obstacles/core/neighbour_grid.h"
#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/track_ids.h"

namespace laser_moving_obstacles {

struct GroupTrackerParams {
  bool enabled = true;
  /// m, objects larger than this (bounding box diagonal of their beams) are never grouped.
  double member_max_extent = 0.45;
  /// m, small objects whose centroids are nearer than this belong to one group.
  double link_distance = 0.5;
  /// m, a group whose members' centroids spread wider than this is not one person.
  double max_span = 0.8;
  /// m, a group continues the previous group predicted nearest, within this: its mean position
  /// jumps by up to a stride as one leg hides behind the other.
  double association_distance = 0.6;
  /// s, a group seen no more is kept this long for one appearing where it is expected; and a MOVING
  /// group stays so this long on members too young to tell.
  double memory = 0.3;
};

/// A group of the current scan.
struct ObjectGroup {
  std::uint32_t id = 0;
  std::vector<std::uint32_t> members;  ///< indices into the scan's TrackedObjects
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, fixed frame: mean of the members
  MotionEstimate motion;
  /// Every member has stood still over half a gait cycle or more.
  bool all_still = false;
};

/// A group track that has been MOVING: a person (or anything that moves in parts close together).
/// It is published as one obstacle made of its parts (see assemblePeople).
struct PersonTrack {
  std::uint32_t id = 0;      ///< from the detector's TrackIds, taken when it first moved
  MotionEstimate motion;     ///< the group's
  std::uint32_t observations = 0;  ///< scans in which the group was seen
  double first_seen = 0.0;         ///< s
  /// Indices into the scan's TrackedObjects of its parts (empty while it is not in this scan); a
  /// member that stood still while the group moved is not one.
  std::vector<std::uint32_t> parts;
  /// Ids of the objects that have been its parts within the last gait cycle, ascending.
  std::vector<std::uint32_t> part_ids;
  /// Its midpoint stood still over the last min_observation_time: the person stopped, whatever
  /// its legs' windows, which hold their last steps for longer, say.
  bool stopped = false;
};

/// Tracks small objects close together as one, a walking person's legs: the group moves by the
/// mean of its members' displacements, is classified by the object rules (docs/decisions/0016),
/// and while MOVING raises to MOVING the members that moved over the last gait cycle.
class GroupTracker {
 public:
  explicit GroupTracker(const GroupTrackerParams& params = GroupTrackerParams()) : params_(params) {}

  const GroupTrackerParams& params() const { return params_; }
  void setParams(const GroupTrackerParams& params) { params_ = params; }

  /// One scan: groups the small objects of `objects` (the ObjectTracker's result for `features`)
  /// and raises members of MOVING groups; person ids from `ids`. Off in the paper-faithful mode.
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
    /// s, the last scan in which fewer than two members had a displacement (one leg hidden behind
    /// the other: the midpoint is the stance leg's, which stands while the person walks).
    double last_single = -INFINITY;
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
  /// What a group's members tell in one scan.
  struct MemberEvidence {
    Eigen::Vector2d step = Eigen::Vector2d::Zero();  ///< m, the measured displacements summed
    double duration = 0.0;       ///< s, their durations summed
    std::size_t measured = 0;    ///< members whose displacement was measured in this scan
    std::size_t real = 0;        ///< of those, real ones
    std::size_t moved = 0;       ///< members that moved by their own tracks: legs
    bool any_moving = false;     ///< a member is MOVING by its own track
    bool supported = false;      ///< a member shows the motion by its own track
    bool fast = false;           ///< a member moves fast while young (movesFastWhileYoung)
    bool corroborated = false;   ///< a member's centroid corroborated its displacements
  };
  /// The evidence of `group`'s members, and their ids into member_ids_, ascending.
  MemberEvidence gatherMembers(const ObjectGroup& group, double stamp, const MotionClassificationParams& motion,
                               const std::vector<TrackedObject>& objects);
  /// Adds the midpoint's displacement to the track's history where every member's was measured,
  /// and re-references the history where members came or went.
  void addMidpointStep(GroupTrack& track, const MemberEvidence& members, const Eigen::Vector2d& previous_position,
                       double stamp);
  /// The group's motion from its history, MOVING only where its members' own tracks show motion.
  void classifyGroup(GroupTrack& track, const MemberEvidence& members, double stamp,
                     const MotionClassificationParams& motion) const;
  /// Adds the scan to a continued or new track whose group now stands at group.position and
  /// stood at `previous_position` (unused for a new track), classifies it and raises its members.
  void advance(GroupTrack& track, const Eigen::Vector2d& previous_position, double stamp,
               const MotionClassificationParams& motion, std::vector<TrackedObject>& objects);
  /// Makes a track that moved a person and finds its parts among its members.
  static void findParts(GroupTrack& track, double stamp, const MotionClassificationParams& motion,
                        const std::vector<TrackedObject>& objects, TrackIds& ids);
  /// Adds `id` as a part seen at `stamp`, or refreshes it.
  static bool stoppedLately(const GroupTrack& track, double stamp, const MotionClassificationParams& motion);
  static void recordPart(GroupTrack& track, std::uint32_t id, double stamp);

  GroupTrackerParams params_;
  std::uint32_t next_id_ = 1;
  std::vector<GroupTrack> tracks_;       ///< the previous scan's groups, then those lost lately
  std::vector<GroupTrack> next_tracks_;
  std::vector<ObjectGroup> groups_;
  std::vector<PersonTrack> people_;
  std::vector<std::int32_t> group_track_;  ///< per current group: continued track, or -1
  std::vector<std::uint8_t> group_continues_;  ///< per current group
  std::vector<std::uint8_t> track_continued_;  ///< per track
  std::vector<std::uint32_t> parent_;      ///< union-find over objects
  std::vector<std::int32_t> root_group_;   ///< per object: the group of its root, or -1
  std::vector<std::uint32_t> member_ids_;  ///< the current group's object ids, being sorted
  std::vector<std::uint32_t> small_objects_;
  std::vector<Candidate> candidates_;
  NeighbourGrid grid_;                     ///< of places_
  std::vector<Eigen::Vector2d> places_;    ///< the small objects', then the tracks' predicted positions
  std::vector<std::uint32_t> near_tracks_;  ///< of one group, ascending
};

}  // namespace laser_moving_obstacles
