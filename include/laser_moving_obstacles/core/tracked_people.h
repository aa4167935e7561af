#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/group_tracker.h"
#include "laser_moving_obstacles/core/object_tracker.h"

namespace laser_moving_obstacles {

/// One person (a group track that has moved, PersonTrack) as the detector reports it: one
/// obstacle made of the objects that are its parts, its legs.
struct TrackedPerson {
  /// id, state, position (mean of its parts, seen and hidden), velocity, observations, displacement and
  /// first_seen of the person; `object` is unused.
  TrackedObject track;
  std::vector<std::uint32_t> parts;         ///< indices into the scan's objects, ascending
  std::vector<std::uint32_t> hidden_parts;  ///< indices into the hidden objects, ascending
};

/// The people of one scan, from the GroupTracker's person tracks, the scan's `objects` with their
/// final states and the `hidden` objects (HiddenObstacles). A hidden object that has been its
/// part is its part again while within `max_span` (m, GroupTrackerParams) of its parts seen. A
/// person is reported while one of its parts is seen or hidden. It is MOVING while a part is (the
/// GroupTracker raises the parts of a MOVING group); a MOVING group without a MOVING part is
/// STATIC where its raised parts lie on a static surface, UNKNOWN where they are too young to
/// tell; otherwise it has its group's state. A person whose parts are all hidden is MOVING (only
/// MOVING objects are reported hidden). Its velocity is the group's while
/// the group is MOVING, else that of its most confident MOVING part.
void assemblePeople(const std::vector<PersonTrack>& person_tracks, const std::vector<TrackedObject>& objects,
                    const std::vector<TrackedObject>& hidden, double max_span, std::vector<TrackedPerson>& people);

}  // namespace laser_moving_obstacles
