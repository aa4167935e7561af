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
  /// m, a MOVING object of the scan this near to where it is expected already reports that place
  /// (a stride, as GroupTrackerParams::max_span).
  double covered_distance = 0.8;
  /// m, a scan that sees the disc of this radius around where it is expected empty ends it.
  double free_radius = 0.1;
};

/// MOVING objects that a scan no longer shows, still reported for a moment where their velocity
/// takes them, until seen again, seen gone or covered by a MOVING object (docs/decisions/0019).
/// Their `object` is not an index into any scan's objects: they have no beams.
class HiddenObstacles {
 public:
  /// One scan at `stamp` (s) with its `objects` in their final states and what it saw
  /// (`visibility`, nullptr: unknown). Returns the hidden MOVING objects, valid until the next call.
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
