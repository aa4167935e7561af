#include "laser_moving_obstacles/core/moving_confirmation.h"

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

void MovingConfirmation::reset() { streaks_.clear(); }

bool MovingConfirmation::confirmedSeen(std::uint32_t id, ObstacleState state, double stamp,
                                       double confirmation_time) {
  Streak& streak = streaks_[id];
  streak.last_seen = stamp;
  if (state != ObstacleState::Moving) {
    streak.moving = false;
    return streak.confirmed;
  }
  if (!streak.moving) {
    streak.moving = true;
    streak.moving_since = stamp;
  }
  streak.confirmed = streak.confirmed || reaches(stamp - streak.moving_since, confirmation_time);
  return streak.confirmed;
}

bool MovingConfirmation::confirmed(std::uint32_t id) const {
  const auto streak = streaks_.find(id);
  return streak != streaks_.end() && streak->second.confirmed;
}

void MovingConfirmation::update(double stamp, double confirmation_time, double memory,
                                std::vector<TrackedPerson>& people, std::vector<TrackedObject>& objects,
                                std::vector<TrackedObject>& hidden) {
  is_part_.assign(objects.size(), 0);
  is_hidden_part_.assign(hidden.size(), 0);
  for (const TrackedPerson& person : people) {
    for (const std::uint32_t i : person.parts) is_part_[i] = 1;
    for (const std::uint32_t i : person.hidden_parts) is_hidden_part_[i] = 1;
  }
  const auto lower = [](TrackedObject& object) {
    object.state = ObstacleState::Unknown;
    object.reason = StateReason::TooYoung;
    object.velocity.setZero();
  };
  // Every track's streak is followed (a leg MOVING as a person's part is confirmed when it is
  // reported on its own); only those reported on their own are lowered.
  for (std::size_t i = 0; i < objects.size(); ++i) {
    TrackedObject& object = objects[i];
    const bool confirmed = confirmedSeen(object.id, object.state, stamp, confirmation_time);
    if (object.state == ObstacleState::Moving && !confirmed && !is_part_[i]) lower(object);
  }
  // A hidden object's prediction neither confirms its track nor ends its streak; an unconfirmed one
  // is not reported (the people's indices of hidden parts follow).
  hidden_index_.resize(hidden.size());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < hidden.size(); ++i) {
    if (!is_hidden_part_[i] && !confirmed(hidden[i].id)) continue;
    hidden_index_[i] = static_cast<std::uint32_t>(kept);
    if (kept != i) hidden[kept] = std::move(hidden[i]);
    ++kept;
  }
  hidden.resize(kept);
  for (TrackedPerson& person : people)
    for (std::uint32_t& i : person.hidden_parts) i = hidden_index_[i];
  for (auto streak = streaks_.begin(); streak != streaks_.end();) {
    if (exceeds(stamp - streak->second.last_seen, memory))
      streak = streaks_.erase(streak);
    else
      ++streak;
  }
}

}  // namespace laser_moving_obstacles
