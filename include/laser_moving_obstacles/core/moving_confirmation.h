#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/tracked_people.h"

namespace laser_moving_obstacles {

/// Confirms motion: an object, or a person made of one object, is reported MOVING once the evidence
/// of its track has said MOVING over `confirmation_time`, in scans that saw it; until then it is
/// UNKNOWN, too young to tell. One scan's evidence on a piece of structure coming into view (a jump
/// of its outline, space an earlier scan saw through) is not enough; a track confirmed once stays
/// so. A person made of two objects within a gait cycle (two legs, or a leg's track going on) is
/// reported as classified (docs/decisions/0043).
class MovingConfirmation {
 public:
  /// One scan at `stamp` (s), after the people are assembled: lowers to UNKNOWN the unconfirmed
  /// MOVING `objects` that are no person's part and `people` of one object (with their parts), and
  /// drops the unconfirmed `hidden` objects that are no person's part (renumbering the people's
  /// hidden parts). `memory` (s): how long a track unseen is remembered.
  void update(double stamp, double confirmation_time, double memory, std::vector<TrackedPerson>& people,
              std::vector<TrackedObject>& objects, std::vector<TrackedObject>& hidden);
  /// Forgets every track.
  void reset();

 private:
  struct Streak {
    double moving_since = 0.0;  ///< s, first scan of the MOVING evidence going on
    double last_seen = 0.0;     ///< s
    bool moving = false;        ///< the evidence says MOVING since moving_since
    bool confirmed = false;
  };

  /// Whether the track's evidence `state` in a scan that saw it confirms it.
  bool confirmedSeen(std::uint32_t id, ObstacleState state, double stamp, double confirmation_time);
  bool confirmed(std::uint32_t id) const;
  /// Lowers the unconfirmed MOVING people of one object, and their parts.
  void confirmPeople(double stamp, double confirmation_time, std::vector<TrackedPerson>& people,
                     std::vector<TrackedObject>& objects, std::vector<TrackedObject>& hidden);
  /// Drops the unconfirmed hidden objects that are no person's part.
  void dropUnconfirmedHidden(std::vector<TrackedPerson>& people, std::vector<TrackedObject>& hidden);

  std::unordered_map<std::uint32_t, Streak> streaks_;
  std::vector<std::uint8_t> is_part_, is_hidden_part_;
  std::vector<std::uint32_t> hidden_index_;  ///< a kept hidden object's new index
};

}  // namespace laser_moving_obstacles
