#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/group_tracker.h"
#include "laser_moving_obstacles/core/object_tracker.h"

namespace laser_moving_obstacles {

/// One person (PersonTrack) as the detector reports it: one obstacle made of its parts, its legs.
struct TrackedPerson {
  /// The person's id, state, position (mean of its parts), velocity, ...; `object` is unused.
  TrackedObject track;
  std::vector<std::uint32_t> parts;         ///< indices into the scan's objects, ascending
  std::vector<std::uint32_t> hidden_parts;  ///< indices into the hidden objects, ascending
  /// How many objects have been its parts within the last gait cycle (PersonTrack::part_ids).
  std::size_t recent_parts = 0;
};

/// The people of one scan from the GroupTracker's `person_tracks`, the scan's `objects` in their
/// final states and the `hidden` ones (a former part within `max_span`, m, of its parts seen). A
/// person is MOVING while a part is; else STATIC on a static surface, UNKNOWN while its parts are
/// too young, or its group's state. Its velocity is the MOVING group's, else its surest MOVING part's.
void assemblePeople(const std::vector<PersonTrack>& person_tracks, const std::vector<TrackedObject>& objects,
                    const std::vector<TrackedObject>& hidden, double max_span, std::vector<TrackedPerson>& people);

}  // namespace laser_moving_obstacles
