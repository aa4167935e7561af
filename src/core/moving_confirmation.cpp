#include "laser_moving_obstacles/core/moving_confirmation.h"

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

namespace {

/// UNKNOWN, too young to tell: its motion is not confirmed yet.
void lower(TrackedObject& object) {
  object.state = ObstacleState::Unknown;
  object.reason = StateReason::TooYoung;
  object.velocity.setZero();
}

}  // namespace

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
  // Every object's streak is followed, parts' too (a leg MOVING as a person's part is confirmed
  // when it is reported on its own); the objects reported on their own are lowered here.
  for (std::size_t i = 0; i < objects.size(); ++i) {
    TrackedObject& object = objects[i];
    const bool confirmed = confirmedSeen(object.id, object.state, stamp, confirmation_time);
    if (object.state == ObstacleState::Moving && !confirmed && !is_part_[i]) lower(object);
  }
  confirmPeople(stamp, confirmation_time, people, objects, hidden);
  dropUnconfirmedHidden(people, hidden);
  for (auto streak = streaks_.begin(); streak != streaks_.end();) {
    if (exceeds(stamp - streak->second.last_seen, memory))
      streak = streaks_.erase(streak);
    else
      ++streak;
  }
}

void MovingConfirmation::confirmPeople(double stamp, double confirmation_time, std::vector<TrackedPerson>& people,
                                       std::vector<TrackedObject>& objects, std::vector<TrackedObject>& hidden) {
  for (TrackedPerson& person : people) {
    TrackedObject& track = person.track;
    // A person seen in this scan follows its streak; one whose parts are all hidden is predicted.
    bool confirmed_person = person.parts.empty() ? confirmed(track.id)
                                                 : confirmedSeen(track.id, track.state, stamp, confirmation_time);
    // Two objects within a gait cycle are two legs, or a leg's track going on: evidence enough.
    confirmed_person = confirmed_person || person.recent_parts >= 2;
    for (const std::uint32_t i : person.parts) confirmed_person = confirmed_person || confirmed(objects[i].id);
    if (track.state != ObstacleState::Moving || confirmed_person) continue;
    lower(track);
    for (const std::uint32_t i : person.parts)
      if (objects[i].state == ObstacleState::Moving) lower(objects[i]);
    for (const std::uint32_t i : person.hidden_parts) lower(hidden[i]);
  }
}

void MovingConfirmation::dropUnconfirmedHidden(std::vector<TrackedPerson>& people,
                                               std::vector<TrackedObject>& hidden) {
  // A hidden object's prediction neither confirms its track nor ends its streak; an unconfirmed one
  // that is no person's part is not reported (the people's indices of hidden parts follow).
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
}

}  // namespace laser_moving_obstacles
