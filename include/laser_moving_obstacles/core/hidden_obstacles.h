#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/object_tracker.h"

namespace laser_moving_obstacles {

/// MOVING objects that a scan no longer shows: a leg behind the other leg, a person passing
/// behind a chair or merged with it for a moment, an object seen with too few beams to make a
/// segment. A planner should not be told that such a person vanished. Each stays reported,
/// MOVING and at the position its velocity predicts, for `memory` after the scan that last
/// showed it, unless a scan shows its id again, or shows a MOVING object within `distance` of
/// where it is expected (the same leg under a new id: one report is enough). Its `object` is not
/// an index into any scan's objects: it has no beams.
class HiddenObstacles {
 public:
  /// One scan at `stamp` (s), whose objects, with their final states, are `objects`. Returns the
  /// MOVING objects of earlier scans that `objects` lacks (by id), last seen at most `memory` (s)
  /// ago, moved on to `stamp` at their velocity, with no MOVING object of `objects` within
  /// `distance` (m). Valid until the next call.
  const std::vector<TrackedObject>& update(double stamp, const std::vector<TrackedObject>& objects,
                                           double memory, double distance);
  /// Forgets every object.
  void reset();

 private:
  struct Remembered {
    TrackedObject object;  ///< as last seen, in the fixed frame
    double last_seen = 0.0;  ///< s
  };

  std::vector<Remembered> remembered_;  ///< MOVING when last seen, and hidden since at most memory
  std::vector<Remembered> next_remembered_;
  std::vector<TrackedObject> hidden_;
  std::vector<std::uint32_t> seen_ids_;  ///< this scan's object ids, ascending
};

}  // namespace laser_moving_obstacles
