#include "laser_moving_obstacles/core/tracked_people.h"

#include <algorithm>
#include <cassert>

namespace laser_moving_obstacles {

namespace {

bool movingWithGroupOnStaticSurface(const TrackedObject& part) {
  return part.moving_with_group && part.state != ObstacleState::Moving;
}

/// The person's state, and its motion from the group or from its most confident MOVING part.
void classifyPerson(const PersonTrack& person, const std::vector<TrackedObject>& objects,
                    const std::vector<TrackedObject>& hidden, TrackedPerson& report) {
  TrackedObject& track = report.track;
  const TrackedObject* most_confident = nullptr;
  bool lowered = false;  // a part moved with the group onto a static surface
  const auto consider = [&](const TrackedObject& part) {
    lowered |= movingWithGroupOnStaticSurface(part);
    if (part.state == ObstacleState::Moving && (!most_confident || part.confidence > most_confident->confidence))
      most_confident = &part;
  };
  for (const std::uint32_t i : report.parts) consider(objects[i]);
  for (const std::uint32_t i : report.hidden_parts) consider(hidden[i]);
  const bool group_moving = person.motion.state == ObstacleState::Moving;
  // A MOVING group whose parts are not MOVING: on a static surface, or too young to tell.
  if (person.stopped) {
    track.state = ObstacleState::Static;  // its legs' windows still hold their last steps
    track.reason = StateReason::Displacement;
  } else if (most_confident) {
    track.state = ObstacleState::Moving;
    track.reason = StateReason::Parts;
  } else if (group_moving) {
    track.state = lowered ? ObstacleState::Static : ObstacleState::Unknown;
    track.reason = lowered ? StateReason::StaticSurface : StateReason::TooYoung;
  } else {
    track.state = person.motion.state;
    track.reason = person.motion.reason;
  }
  const bool group_motion = group_moving || !most_confident || person.stopped;
  track.confidence = group_motion ? person.motion.confidence : most_confident->confidence;
  track.velocity = group_motion ? person.motion.velocity : most_confident->velocity;
  track.velocity_covariance =
      group_motion ? person.motion.velocity_covariance : most_confident->velocity_covariance;
  if (track.state != ObstacleState::Moving) track.velocity.setZero();
}

}  // namespace

void assemblePeople(const std::vector<PersonTrack>& person_tracks, const std::vector<TrackedObject>& objects,
                    const std::vector<TrackedObject>& hidden, double max_span, std::vector<TrackedPerson>& people) {
  std::vector<std::uint8_t> hidden_taken(hidden.size(), 0);
  std::size_t count = 0;
  for (const PersonTrack& person : person_tracks) {
    // Assigned in place: the vectors of the entries keep their capacity from scan to scan.
    if (count == people.size()) people.emplace_back();
    TrackedPerson& report = people[count];
    report.parts = person.parts;  // ascending, as the group's members
    report.hidden_parts.clear();
    report.recent_parts = person.part_ids.size();
    assert(std::is_sorted(report.parts.begin(), report.parts.end()));
    assert(std::all_of(report.parts.begin(), report.parts.end(), [&](std::uint32_t i) { return i < objects.size(); }));
    Eigen::Vector2d seen = Eigen::Vector2d::Zero();
    for (const std::uint32_t i : report.parts) seen += objects[i].position;
    if (!report.parts.empty()) seen /= static_cast<double>(report.parts.size());
    for (std::uint32_t k = 0; k < hidden.size(); ++k) {
      if (hidden_taken[k] ||
          !std::binary_search(person.part_ids.begin(), person.part_ids.end(), hidden[k].id))
        continue;
      // A leg is within a stride of the other: a group that went on without it is something else.
      if (!report.parts.empty() && (hidden[k].position - seen).norm() > max_span) continue;
      hidden_taken[k] = 1;
      report.hidden_parts.push_back(k);
    }
    if (report.parts.empty() && report.hidden_parts.empty()) continue;
    TrackedObject& track = report.track;
    track = TrackedObject();
    track.id = person.id;
    track.observations = person.observations;
    track.first_seen = person.first_seen;
    track.displacement = person.motion.displacement;
    // Between its legs, those seen and those hidden where they are expected.
    track.position = seen * static_cast<double>(report.parts.size());
    for (const std::uint32_t k : report.hidden_parts) track.position += hidden[k].position;
    track.position /= static_cast<double>(report.parts.size() + report.hidden_parts.size());
    classifyPerson(person, objects, hidden, report);
    ++count;
  }
  people.resize(count);
}

}  // namespace laser_moving_obstacles
