#include "laser_moving_obstacles/core/group_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "laser_moving_obstacles/core/durations.h"
#include "laser_moving_obstacles/core/one_to_one_assignment.h"

namespace laser_moving_obstacles {

namespace {

/// An object has stood still once its track has stayed below the holding speed over this fraction
/// of the gait cycle or more: a leg of a walking person swings within any such stretch of its track,
/// unless its track began as it came to stand (then it is still for a moment at the end of its stance).
constexpr double kStillObservationFraction = 0.5;

bool stoodStill(const TrackedObject& object, const MotionClassificationParams& motion) {
  return object.state != ObstacleState::Moving &&
         reaches(object.gait_duration, kStillObservationFraction * motion.gait_cycle_duration) &&
         object.gait_speed <= holdingSpeed(motion);
}

/// Whether the object has moved over its gait cycle, as far as its track tells: a leg, the one
/// that stands between two steps too. An object first seen in this scan tells nothing yet.
bool movedByItsTrack(const TrackedObject& object, const MotionClassificationParams& motion) {
  return object.gait_duration > 0.0 && object.gait_speed > holdingSpeed(motion);
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

void GroupTracker::reset() {
  tracks_.clear();
  next_tracks_.clear();
  groups_.clear();
  people_.clear();
}

void GroupTracker::formGroups(const ScanFeatures& features, const MotionClassificationParams& motion,
                              const std::vector<TrackedObject>& objects) {
  groups_.clear();
  small_objects_.clear();
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    const std::uint32_t object = objects[i].object;
    if (object < features.objects.size() &&
        features.extentWithin(features.objects[object], params_.member_max_extent))
      small_objects_.push_back(i);
  }
  // Single-link clusters of the small objects' centroids (the same whatever the order of links).
  parent_.resize(objects.size());
  for (std::uint32_t i = 0; i < parent_.size(); ++i) parent_[i] = i;
  places_.clear();
  for (const std::uint32_t i : small_objects_) places_.push_back(objects[i].position);
  grid_.build(places_, params_.link_distance);
  const double link_squared = params_.link_distance * params_.link_distance;
  grid_.forEachPair([&](std::uint32_t a, std::uint32_t b) {
    if ((places_[a] - places_[b]).squaredNorm() <= link_squared)
      parent_[findRoot(parent_, small_objects_[a])] = findRoot(parent_, small_objects_[b]);
  });
  // small_objects_ is ascending, so each group's members are too.
  root_group_.assign(objects.size(), -1);
  for (const std::uint32_t i : small_objects_) {
    const std::uint32_t root = findRoot(parent_, i);
    if (root_group_[root] < 0) {
      root_group_[root] = static_cast<std::int32_t>(groups_.size());
      groups_.emplace_back();
    }
    groups_[static_cast<std::size_t>(root_group_[root])].members.push_back(i);
  }
  // Too wide to be one person: leave its members alone.
  const double span_squared = params_.max_span * params_.max_span;
  groups_.erase(std::remove_if(groups_.begin(), groups_.end(),
                               [&](const ObjectGroup& group) {
                                 for (const std::uint32_t i : group.members)
                                   for (const std::uint32_t j : group.members)
                                     if ((objects[i].position - objects[j].position).squaredNorm() > span_squared)
                                       return true;
                                 return false;
                               }),
                groups_.end());
  for (ObjectGroup& group : groups_) {
    group.position.setZero();
    for (const std::uint32_t i : group.members) group.position += objects[i].position;
    group.position /= static_cast<double>(group.members.size());
    group.all_still = std::all_of(group.members.begin(), group.members.end(),
                                  [&](std::uint32_t i) { return stoodStill(objects[i], motion); });
  }
}

bool GroupTracker::sharesMember(const GroupTrack& track, const ObjectGroup& group,
                                const std::vector<TrackedObject>& objects) {
  return std::any_of(group.members.begin(), group.members.end(), [&](std::uint32_t i) {
    return std::binary_search(track.member_ids.begin(), track.member_ids.end(), objects[i].id);
  });
}

void GroupTracker::associate(double stamp, const std::vector<TrackedObject>& objects) {
  // Each previous group (or one lost within the memory), moved on by its velocity, continues in
  // the nearest current group; not in one whose members all stood still, unless it shared one or
  // stood still itself (docs/decisions/0025).
  candidates_.clear();
  places_.clear();
  for (const GroupTrack& track : tracks_)
    places_.push_back(track.group.position + track.group.motion.velocity * (stamp - track.last_stamp));
  grid_.build(places_, params_.association_distance);
  const double gate_squared = params_.association_distance * params_.association_distance;
  for (std::uint32_t g = 0; g < groups_.size(); ++g) {
    near_tracks_.clear();
    grid_.forEachCandidate(groups_[g].position, [&](std::uint32_t t) { near_tracks_.push_back(t); });
    std::sort(near_tracks_.begin(), near_tracks_.end());  // the candidates in one order, for the sort below
    for (const std::uint32_t t : near_tracks_) {
      const GroupTrack& track = tracks_[t];
      if (groups_[g].all_still && !track.group.all_still && !sharesMember(track, groups_[g], objects)) continue;
      const double distance_squared = (groups_[g].position - places_[t]).squaredNorm();
      if (distance_squared <= gate_squared) candidates_.push_back(Candidate{g, t, distance_squared});
    }
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  group_track_.assign(groups_.size(), -1);
  assignOneToOne(
      candidates_, groups_.size(), tracks_.size(), group_continues_, track_continued_,
      [](const Candidate& candidate) { return candidate.group; },
      [](const Candidate& candidate) { return candidate.track; },
      [&](const Candidate& candidate) { group_track_[candidate.group] = static_cast<std::int32_t>(candidate.track); });
}

void GroupTracker::update(double stamp, const ScanFeatures& features, const MotionClassificationParams& motion,
                          std::vector<TrackedObject>& objects, TrackIds& ids) {
  if (!params_.enabled || motion.mode != ClassificationMode::RateIndependent) {
    reset();
    return;
  }
  formGroups(features, motion, objects);
  associate(stamp, objects);
  next_tracks_.resize(groups_.size());
  for (std::uint32_t g = 0; g < groups_.size(); ++g) {
    GroupTrack& track = next_tracks_[g];
    if (group_track_[g] >= 0) {
      track = std::move(tracks_[static_cast<std::size_t>(group_track_[g])]);
    } else {
      track = GroupTrack();
      track.group.id = next_id_++;
      track.first_seen = stamp;
      for (const std::uint32_t i : groups_[g].members)
        track.first_seen = std::min(track.first_seen, objects[i].first_seen);
      track.last_supported = stamp;
    }
    track.group.members.swap(groups_[g].members);
    const Eigen::Vector2d previous_position = track.group.position;
    track.group.position = groups_[g].position;
    track.group.all_still = groups_[g].all_still;
    advance(track, previous_position, stamp, motion, objects);
    findParts(track, stamp, motion, objects, ids);
    groups_[g] = track.group;
  }
  // A person whose legs are hidden for a moment, or merged with something larger, is expected
  // back near where they were heading.
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (!track_continued_[t] && within(stamp - tracks_[t].last_stamp, params_.memory))
      next_tracks_.push_back(std::move(tracks_[t]));
  }
  tracks_.swap(next_tracks_);
  // Assigned in place: the vectors of the entries keep their capacity from scan to scan.
  std::size_t people = 0;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (tracks_[t].person.id == 0) continue;
    if (people == people_.size()) people_.emplace_back();
    PersonTrack& person = people_[people++];
    person = tracks_[t].person;
    if (t >= groups_.size()) person.parts.clear();  // lost within the memory: not in this scan
  }
  people_.resize(people);
}

// The midpoint's displacements over the last min_observation_time, judged as a MOVING track's
// (below the holding speed it is STATIC): a person who stops is seen still sooner than the window
// says. Only a midpoint of two legs in every scan of that time tells: one leg alone stands while
// the person walks.
bool GroupTracker::stoppedLately(const GroupTrack& track, double stamp, const MotionClassificationParams& motion) {
  if (!exceeds(stamp - track.last_single, motion.min_observation_time)) return false;
  const MotionEstimate recent =
      track.history.classifySince(motion, stamp - motion.min_observation_time, stamp, track.group.position,
                                  track.first_seen, track.observations, ObstacleState::Moving, RealSupport::Never,
                                  false);
  return recent.state == ObstacleState::Static;
}

void GroupTracker::recordPart(GroupTrack& track, std::uint32_t id, double stamp) {
  std::vector<std::uint32_t>& part_ids = track.person.part_ids;
  const auto at = std::lower_bound(part_ids.begin(), part_ids.end(), id);
  const std::size_t k = static_cast<std::size_t>(at - part_ids.begin());
  if (at == part_ids.end() || *at != id) {
    part_ids.insert(at, id);
    track.part_last_seen.insert(track.part_last_seen.begin() + static_cast<std::ptrdiff_t>(k), stamp);
  }
  track.part_last_seen[k] = stamp;
}

// A group is a person from its first scan MOVING on. Its parts are the members that move by
// their own tracks, or have been its parts lately (a leg standing while the person waits), or,
// while it moves, are too young to tell (a leg seen again). A member that stood still while it
// moved is not one: a chair leg the person passes.
void GroupTracker::findParts(GroupTrack& track, double stamp, const MotionClassificationParams& motion,
                             const std::vector<TrackedObject>& objects, TrackIds& ids) {
  PersonTrack& person = track.person;
  const bool moving = track.group.motion.state == ObstacleState::Moving;
  if (person.id == 0 && !moving) return;
  if (person.id == 0) {
    person.id = ids.take();
    person.first_seen = track.first_seen;
  }
  person.motion = track.group.motion;
  person.stopped = stoppedLately(track, stamp, motion);
  person.observations = track.observations;
  person.parts.clear();
  for (const std::uint32_t i : track.group.members) {
    const TrackedObject& object = objects[i];
    const bool known = std::binary_search(person.part_ids.begin(), person.part_ids.end(), object.id);
    const bool moves = object.state == ObstacleState::Moving || movedByItsTrack(object, motion);
    const bool young = object.gait_duration <= 0.0;
    if (moving && stoodStill(object, motion)) continue;
    if (!moves && !known && !(moving && young)) continue;
    if (moves || known) recordPart(track, object.id, stamp);
    person.parts.push_back(i);
  }
  // Parts not seen as such over the last gait cycle are forgotten.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < person.part_ids.size(); ++k) {
    if (!within(stamp - track.part_last_seen[k], motion.gait_cycle_duration)) continue;
    person.part_ids[kept] = person.part_ids[k];
    track.part_last_seen[kept++] = track.part_last_seen[k];
  }
  person.part_ids.resize(kept);
  track.part_last_seen.resize(kept);
}

GroupTracker::MemberEvidence GroupTracker::gatherMembers(const ObjectGroup& group, double stamp,
                                                         const MotionClassificationParams& motion,
                                                         const std::vector<TrackedObject>& objects) {
  MemberEvidence members;
  member_ids_.clear();
  for (const std::uint32_t i : group.members) {
    const TrackedObject& object = objects[i];
    member_ids_.push_back(object.id);
    const bool moved_by_its_track = movedByItsTrack(object, motion);
    members.moved += moved_by_its_track;
    members.any_moving |= object.state == ObstacleState::Moving;
    members.corroborated |= object.centroid_corroborated;
    const bool tracked_long_enough = reaches(object.gait_duration, motion.min_observation_time);
    members.fast |= movesFastWhileYoung(motion, object.gait_duration, object.gait_speed);
    members.supported |= object.state == ObstacleState::Moving || (tracked_long_enough && moved_by_its_track);
    if (object.latest_sample.stamp != stamp) continue;
    members.step += object.latest_sample.displacement;
    members.duration += object.latest_sample.duration;
    members.real += object.latest_sample.real;
    ++members.measured;
  }
  std::sort(member_ids_.begin(), member_ids_.end());
  return members;
}

void GroupTracker::addMidpointStep(GroupTrack& track, const MemberEvidence& members,
                                   const Eigen::Vector2d& previous_position, double stamp) {
  const ObjectGroup& group = track.group;
  const bool first_scan = track.observations == 0;
  // Only when every member's displacement was measured is their mean the midpoint's: a leg without
  // one (a new track, a split or merge) is often the swinging one, and the others alone would say
  // the person stands.
  const std::size_t measured = members.measured;
  if (!first_scan && measured == group.members.size()) {
    DisplacementSample sample;
    sample.stamp = stamp;
    sample.duration = members.duration / static_cast<double>(measured);
    sample.displacement = members.step / static_cast<double>(measured);
    sample.real = 2 * members.real > measured;
    sample.start_position = previous_position;
    track.history.add(sample);
  }
  if (!first_scan && member_ids_ != track.member_ids) {
    // Members came or went: the mean position jumps without anyone moving.
    const Eigen::Vector2d moved = measured > 0 ? Eigen::Vector2d(members.step / static_cast<double>(measured))
                                               : Eigen::Vector2d::Zero();
    track.history.shiftStartPositions(group.position - (previous_position + moved));
  }
}

void GroupTracker::classifyGroup(GroupTrack& track, const MemberEvidence& members, double stamp,
                                 const MotionClassificationParams& motion) const {
  ObjectGroup& group = track.group;
  // With a member MOVING by its own points the group need only hold the lower threshold; without,
  // it passes the whole test on its own displacements while a member moved fast by its own track.
  // A group of two or more legs needs no real displacements, and its midpoint corroborates them
  // only where a member's own centroid does (docs/decisions/0016).
  const ObstacleState previous = group.motion.state;
  ObstacleState evidence = members.any_moving ? ObstacleState::Moving : previous;
  const bool several =
      group.members.size() >= 2 || within(stamp - track.last_pair, motion.gait_cycle_duration);
  const RealSupport real_support = several ? RealSupport::Never : RealSupport::ToBecome;
  group.motion = track.history.classify(motion, stamp, group.position, track.first_seen, track.observations,
                                        evidence, real_support, several && members.corroborated);
  if (group.motion.state == ObstacleState::Moving && members.fast) evidence = ObstacleState::Moving;
  // Grouping only carries motion that a member's own points show, now or, through members too
  // young to tell (legs seen again), within the memory.
  if (members.supported) track.last_supported = stamp;
  if (group.motion.state == ObstacleState::Moving &&
      (evidence != ObstacleState::Moving || !within(stamp - track.last_supported, params_.memory))) {
    group.motion.state = ObstacleState::Static;
    group.motion.reason = StateReason::Parts;  // no member shows the motion
  }
}

void GroupTracker::advance(GroupTrack& track, const Eigen::Vector2d& previous_position, double stamp,
                           const MotionClassificationParams& motion,
                           std::vector<TrackedObject>& objects) {
  ObjectGroup& group = track.group;
  // The midpoint of the members moves by the mean of their displacements.
  const MemberEvidence members = gatherMembers(group, stamp, motion, objects);
  if (members.moved >= 2) track.last_pair = stamp;
  if (members.measured < 2) track.last_single = stamp;
  addMidpointStep(track, members, previous_position, stamp);
  track.member_ids.swap(member_ids_);
  track.last_stamp = stamp;
  ++track.observations;
  track.history.expire(stamp, motion);
  classifyGroup(track, members, stamp, motion);
  if (group.motion.state != ObstacleState::Moving) return;

  for (const std::uint32_t i : group.members) {
    TrackedObject& object = objects[i];
    if (object.state == ObstacleState::Moving) continue;
    // The stance leg has moved over the gait cycle, and so has, as far as its short track tells,
    // a leg seen again after it was hidden; a chair leg the person passes has stood still.
    if (!movedByItsTrack(object, motion)) continue;
    object.state = ObstacleState::Moving;
    object.reason = StateReason::Group;
    object.moving_with_group = true;
    object.confidence = group.motion.confidence;
    object.velocity = group.motion.velocity;
    object.velocity_covariance = group.motion.velocity_covariance;
  }
}

}  // namespace laser_moving_obstacles
