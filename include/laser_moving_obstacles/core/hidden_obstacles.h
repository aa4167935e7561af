#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/object_tracker.h"
#include "laser_moving_obstacles/core/scan_visibility.h"

namespace laser_moving_obstacles {

struct HiddenObstacleParams {
  /// s, a MOVING object seen no more is reported this long at most (0: never).
  double memory = 0.5;
  /// m, it is moved on at its velocity this far at most.
  double reach = 0.2;
  /// m, a MOVING object of the scan this near to where it is expected already reports that place:
  /// the same leg under a new id, or the other leg of the same person, up to a stride away (as
  /// GroupTrackerParams::max_span).
  double covered_distance = 0.8;
  /// m, a scan that sees the disc of this radius around where it is expected empty ends it.
  double free_radius = 0.1;
};

/// MOVING objects that a scan no longer shows: a leg behind the other leg, a person passing
/// behind a chair or merged with it for a moment, an object seen with too few beams to make a
/// segment. A planner should not be told that such a person vanished. Each stays reported,
/// MOVING, for `memory` after the scan that last showed it, where its velocity takes it up to
/// `reach` away (a leg soon stands, a person may turn). It ends when a scan shows its id again,
/// or sees that place empty (nothing hides it there: it went elsewhere). It is not reported while
/// a MOVING object of the scan lies within `covered_distance` of where it is expected (the same
/// leg under a new id, or the person's other leg: one report is enough). Its `object` is not an
/// index into any scan's objects: it has no beams. An object reported MOVING for one scan by
/// entering space seen empty (StateReason::FreeSpaceEntry) has no motion of its own to predict
/// and is not remembered.
class HiddenObstacles {
 public:
  /// One scan at `stamp` (s), whose objects, with their final states, are `objects`, and which
  /// saw `visibility` (nullptr: nothing is known of what it saw). Returns the MOVING objects of
  /// earlier scans that are hidden in it, as described above. Valid until the next call.
  const std::vector<TrackedObject>& update(double stamp, const std::vector<TrackedObject>& objects,
                                           const HiddenObstacleParams& params,
                                           const ScanVisibility* visibility = nullptr);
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
