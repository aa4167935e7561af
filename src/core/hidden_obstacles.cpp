#include "laser_moving_obstacles/core/hidden_obstacles.h"

#include <algorithm>

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

void HiddenObstacles::reset() {
  remembered_.clear();
  next_remembered_.clear();
  hidden_.clear();
}

const std::vector<TrackedObject>& HiddenObstacles::update(double stamp,
                                                          const std::vector<TrackedObject>& objects,
                                                          const HiddenObstacleParams& params,
                                                          const ScanVisibility* visibility) {
  seen_ids_.clear();
  for (const TrackedObject& object : objects) seen_ids_.push_back(object.id);
  std::sort(seen_ids_.begin(), seen_ids_.end());

  hidden_.clear();
  next_remembered_.clear();
  for (Remembered& remembered : remembered_) {
    const double hidden_for = stamp - remembered.last_seen;
    if (!within(hidden_for, params.memory) || hidden_for < 0.0) continue;
    if (std::binary_search(seen_ids_.begin(), seen_ids_.end(), remembered.object.id)) continue;
    TrackedObject predicted = remembered.object;
    const double speed = predicted.velocity.norm();
    const double moved_for = speed > 0.0 ? std::min(hidden_for, params.reach / speed) : hidden_for;
    predicted.position = predicted.expectedPosition(moved_for);
    predicted.reason = StateReason::Hidden;
    if (visibility != nullptr && visibility->seesFree(predicted.position, params.free_radius)) continue;
    next_remembered_.push_back(std::move(remembered));
    const bool covered = std::any_of(objects.begin(), objects.end(), [&](const TrackedObject& seen) {
      return seen.state == ObstacleState::Moving &&
             (seen.position - predicted.position).norm() <= params.covered_distance;
    });
    if (!covered) hidden_.push_back(predicted);
  }
  // Predicted on their velocity: the objects MOVING by their tracks, not those reported MOVING for
  // one scan by entering space seen empty, whose tracks have shown no motion.
  for (const TrackedObject& object : objects) {
    if (object.state == ObstacleState::Moving && object.reason != StateReason::FreeSpaceEntry)
      next_remembered_.push_back(Remembered{object, stamp});
  }
  remembered_.swap(next_remembered_);
  return hidden_;
}

}  // namespace laser_moving_obstacles
