#include "laser_moving_obstacles/core/object_tracker.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "laser_moving_obstacles/core/durations.h"
#include "laser_moving_obstacles/core/one_to_one_assignment.h"

namespace laser_moving_obstacles {

namespace {

/// m, centroid of an object's valid beams in the sensor frame.
Eigen::Vector2d objectCentroid(const ScanFeatures& features, const ScanObject& object) {
  if (object.centroid.allFinite()) return object.centroid;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  std::uint32_t count = 0;
  for (std::uint32_t k = object.beams.begin; k < object.beams.end; ++k) {
    const std::uint32_t beam = features.segment_beams[k];
    if (beam >= features.points.size()) continue;
    const Point2& point = features.points[beam];
    if (!point.allFinite()) continue;
    sum += point.cast<double>();
    ++count;
  }
  if (count > 0) return sum / count;
  // No beam points (hand-made features): the mean of its significant points.
  for (std::uint32_t k = object.significant_points.begin; k < object.significant_points.end; ++k) {
    sum += features.significant_points[k].position.cast<double>();
    ++count;
  }
  return count > 0 ? Eigen::Vector2d(sum / count) : sum;
}

/// m, `sigmas` standard deviations of the difference of two positions of an object standing still.
double positionDifferenceBound(double sigmas, const MotionClassificationParams& params) {
  return sigmas * std::sqrt(2.0) * params.position_sigma;
}

/// m, the legs of one person lie within this of each other (the group tracker's default
/// link_distance).
constexpr double kLegPartnerDistance = 0.5;

}  // namespace

ObjectTracker::ObjectTracker(const MotionClassificationParams& params) : params_(params) {}

void ObjectTracker::reset() {
  tracks_.clear();
  next_tracks_.clear();
  lost_tracks_.clear();
  next_lost_tracks_.clear();
  objects_.clear();
}

long ObjectTracker::lostTrackNear(const Eigen::Vector2d& position, double stamp) const {
  long nearest = -1;
  double nearest_distance = params_.lost_track_distance;
  for (std::size_t k = 0; k < lost_tracks_.size(); ++k) {
    if (lost_recovered_[k]) continue;
    const Eigen::Vector2d expected = lost_tracks_[k].object.expectedPosition(stamp - lost_tracks_[k].last_stamp);
    const double distance = (position - expected).norm();
    if (distance <= nearest_distance) {
      nearest = static_cast<long>(k);
      nearest_distance = distance;
    }
  }
  return nearest;
}

void ObjectTracker::recoverLostTrack(std::size_t lost, const Eigen::Vector2d& position, double stamp,
                                     Track& track) {
  track = std::move(lost_tracks_[lost]);
  lost_recovered_[lost] = 1;
  // No point of the object was matched over the gap: its centroid's move is the displacement, and
  // it is not real.
  DisplacementSample gap;
  gap.stamp = stamp;
  gap.duration = stamp - track.last_stamp;
  gap.displacement = position - track.object.position;
  gap.real = false;
  gap.start_position = track.object.position;
  track.history.add(gap);
  track.object.latest_sample = gap;
  track.last_stamp = stamp;
}

bool ObjectTracker::mayBeSwingingLegBesideStanceLeg(const Track& track, double stamp,
                                          const ScanFeatures& current) const {
  const TrackedObject& object = track.object;
  if (object.state != ObstacleState::Unknown || object.gait_speed <= params_.moving_speed ||
      reaches(object.gait_duration, fastYoungObservationTime(params_)))
    return false;
  const WindowMotion whole = track.history.window(-INFINITY, object.position);
  if (whole.count < 2 || whole.real_samples < whole.count ||
      whole.sum.norm() <= positionDifferenceBound(2.0, params_))
    return false;
  const double distance_squared = kLegPartnerDistance * kLegPartnerDistance;
  return std::any_of(objects_.begin(), objects_.end(), [&](const TrackedObject& other) {
    return reaches(stamp - other.first_seen, params_.min_observation_time) &&
           (other.position - object.position).squaredNorm() <= distance_squared &&
           current.extentWithin(current.objects[other.object], params_.corroboration_max_extent);
  });
}

void ObjectTracker::keepLostTracks(double stamp, const ScanFeatures& current) {
  next_lost_tracks_.clear();
  for (std::size_t k = 0; k < lost_tracks_.size(); ++k) {
    if (!lost_recovered_[k] && within(stamp - lost_tracks_[k].last_stamp, lost_tracks_[k].lost_memory))
      next_lost_tracks_.push_back(std::move(lost_tracks_[k]));
  }
  // tracks_ holds the previous scan's tracks; those no object continued have ended. A far leg
  // hidden behind the other for a scan would start its track again, often before the track could
  // show the motion.
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (track_taken_[t]) continue;
    Track& track = tracks_[t];
    const TrackedObject& object = track.object;
    if (object.state == ObstacleState::Moving ||
        (object.state == ObstacleState::Unknown &&
         movesFastWhileYoung(params_, object.gait_duration, object.gait_steady_speed))) {
      track.lost_memory = params_.lost_track_memory;
    } else if (mayBeSwingingLegBesideStanceLeg(track, stamp, current)) {
      // Its next moment comes within a few scans, or it was not a leg.
      track.lost_memory = std::min(params_.lost_track_memory, fastYoungObservationTime(params_));
    } else {
      continue;
    }
    next_lost_tracks_.push_back(std::move(track));
  }
  lost_tracks_.swap(next_lost_tracks_);
}

void ObjectTracker::countVotes(const ScanFeatures& current,
                               const std::vector<SignificantPoint>& previous_points,
                               const std::vector<SignificantPointPair>& pairs) {
  votes_.clear();
  for (const SignificantPointPair& pair : pairs) {
    if (pair.previous >= previous_points.size() || pair.current >= current.significant_points.size())
      continue;
    const std::uint32_t track = previous_points[pair.previous].object;
    const std::uint32_t object = current.significant_points[pair.current].object;
    if (track >= tracks_.size() || object >= current.objects.size()) continue;
    votes_.push_back(Vote{object, track, 1});
  }
  std::sort(votes_.begin(), votes_.end(), [](const Vote& a, const Vote& b) {
    return a.object != b.object ? a.object < b.object : a.track < b.track;
  });
  std::size_t merged = 0;
  for (std::size_t k = 0; k < votes_.size(); ++k) {
    if (merged > 0 && votes_[merged - 1].object == votes_[k].object &&
        votes_[merged - 1].track == votes_[k].track) {
      ++votes_[merged - 1].count;
    } else {
      votes_[merged++] = votes_[k];
    }
  }
  votes_.resize(merged);
  // Most pairs first; on a tie the older track (smaller id) wins.
  std::sort(votes_.begin(), votes_.end(), [this](const Vote& a, const Vote& b) {
    if (a.count != b.count) return a.count > b.count;
    const std::uint32_t id_a = tracks_[a.track].object.id, id_b = tracks_[b.track].object.id;
    if (id_a != id_b) return id_a < id_b;
    return a.object < b.object;
  });
}

void ObjectTracker::assignContinuations(std::size_t object_count) {
  object_track_.assign(object_count, -1);
  assignOneToOne(
      votes_, object_count, tracks_.size(), object_continues_, track_taken_,
      [](const Vote& vote) { return vote.object; }, [](const Vote& vote) { return vote.track; },
      [&](const Vote& vote) { object_track_[vote.object] = static_cast<std::int32_t>(vote.track); });
}

void ObjectTracker::buildNextTracks(double stamp, const Pose2& sensor_pose, const ScanFeatures& current,
                                    bool recover_lost) {
  const std::size_t object_count = current.objects.size();
  next_tracks_.resize(object_count);
  // Split parts first: they copy the history of the track they come from, which the
  // continuations below then move away.
  for (std::uint32_t object = 0; object < object_count; ++object) {
    if (object_track_[object] >= 0) continue;
    Track& track = next_tracks_[object];
    const Vote* origin = nullptr;
    for (const Vote& vote : votes_) {
      if (vote.object == object) {
        origin = &vote;  // votes_ is sorted by count: the first one has most pairs
        break;
      }
    }
    if (!origin && recover_lost) {
      const Eigen::Vector2d position =
          sensor_pose.transform(objectCentroid(current, current.objects[object]));
      const long lost = lostTrackNear(position, stamp);
      if (lost >= 0) {
        recoverLostTrack(static_cast<std::size_t>(lost), position, stamp, track);
        continue;  // keeps its id
      }
    }
    if (origin) {
      track = tracks_[origin->track];
    } else {
      track.history.clear();
      track.intact_since = -INFINITY;
      track.object = TrackedObject();
      track.object.first_seen = stamp;
      track.last_stamp = stamp;
    }
    track.object.id = ids_.take();
  }
  for (std::uint32_t object = 0; object < object_count; ++object) {
    if (object_track_[object] < 0) continue;
    next_tracks_[object] = std::move(tracks_[static_cast<std::size_t>(object_track_[object])]);
  }
}

void ObjectTracker::markReshapedObjects(double stamp, const std::vector<ObjectDisplacement>& displacements,
                                        double position_noise) {
  const std::size_t object_count = next_tracks_.size();
  reshaped_objects_.assign(object_count, 0);
  // votes_ holds each (object, track) pair once: more than one vote per object or per track is a
  // merge or a split.
  object_votes_.assign(object_count, 0);
  track_votes_.assign(tracks_.size(), 0);
  for (const Vote& vote : votes_) {
    ++object_votes_[vote.object];
    ++track_votes_[vote.track];
  }
  for (const Vote& vote : votes_)
    if (object_votes_[vote.object] > 1 || track_votes_[vote.track] > 1) reshaped_objects_[vote.object] = 1;
  // So did an object that moved faster than any object moves: its points now lie on another
  // surface (one behind it seen past its edge, a neighbour it touched).
  if (params_.mode == ClassificationMode::RateIndependent) {
    for (std::uint32_t object = 0; object < object_count && object < displacements.size(); ++object) {
      const Track& track = next_tracks_[object];
      if (displacements[object].pairs == 0 || track.object.observations == 0) continue;
      const double largest = params_.max_object_speed * (stamp - track.last_stamp) + position_noise;
      if (displacements[object].robust.norm() > largest) reshaped_objects_[object] = 1;
    }
  }
}

void ObjectTracker::addDisplacement(Track& track, const ObjectDisplacement& displacement, double stamp,
                                    const Pose2& sensor_pose) {
  // The paper averages every pair (eq. 15); the default takes the robust median of the real
  // pairs, so that apparent points and points wandering along curved outlines do not count.
  const Eigen::Vector2d in_sensor_frame =
      params_.mode == ClassificationMode::PaperFaithful ? displacement.mean : displacement.robust;
  // Real when most of its pairs support motion (MotionSupport): an object seen between two
  // occluders has one misjudged real end at most, and that end slides with the shadows.
  DisplacementSample sample;
  sample.stamp = stamp;
  sample.duration = stamp - track.last_stamp;
  sample.displacement = sensor_pose.rotate(in_sensor_frame);
  sample.real = 2 * displacement.supported_pairs > displacement.pairs;
  sample.start_position = track.object.position;
  track.history.add(sample);
  track.object.latest_sample = sample;
}

void ObjectTracker::advanceTrack(Track& track, std::uint32_t object, bool has_history,
                                 const Eigen::Vector2d& previous_position, double stamp, const Pose2& sensor_pose,
                                 const ScanFeatures& current, double position_noise) {
  track.last_stamp = stamp;
  ++track.object.observations;
  track.object.object = object;
  track.object.position = sensor_pose.transform(objectCentroid(current, current.objects[object]));
  const Eigen::Vector2d centroid_jump = track.object.position - previous_position;
  // A reshaped object adds no displacement: its centroid's jump beyond the noise of two positions
  // is the change of shape, and the history is re-referenced to it (docs/decisions/0014).
  if (reshaped_objects_[object] && has_history && centroid_jump.norm() > position_noise) {
    track.history.shiftStartPositions(centroid_jump);
  }
  // Displacements count towards MOVING only from the scan after the first in which the object is
  // seen whole (not cut by the scan's edge) and not merged (docs/decisions/0013).
  if (current.cutByScanEdge(current.objects[object]))
    track.intact_since = INFINITY;
  else if (track.intact_since == INFINITY || (has_history && object_votes_[object] > 1))
    track.intact_since = stamp;
  // Only a track not yet MOVING can use the corroboration: the extent is measured for those.
  const bool small = track.object.state != ObstacleState::Moving &&
                     current.extentWithin(current.objects[object], params_.corroboration_max_extent);
  classify(track, stamp, small);
}

const std::vector<TrackedObject>& ObjectTracker::update(
    double stamp, const Pose2& sensor_pose, const ScanFeatures& current,
    const std::vector<SignificantPoint>& previous_points,
    const std::vector<SignificantPointPair>& pairs,
    const std::vector<ObjectDisplacement>& displacements) {
  const std::size_t object_count = current.objects.size();
  assert(displacements.size() == object_count);  // one per current object
  countVotes(current, previous_points, pairs);
  assignContinuations(object_count);
  const bool recover_lost =
      params_.mode == ClassificationMode::RateIndependent && params_.lost_track_memory > 0.0;
  if (!recover_lost) lost_tracks_.clear();
  lost_recovered_.assign(lost_tracks_.size(), 0);
  buildNextTracks(stamp, sensor_pose, current, recover_lost);
  // m, how far apart two positions of an object still standing can lie.
  const double position_noise = positionDifferenceBound(3.0, params_);
  markReshapedObjects(stamp, displacements, position_noise);

  objects_.resize(object_count);
  for (std::uint32_t object = 0; object < object_count; ++object) {
    Track& track = next_tracks_[object];
    const bool has_history = track.object.observations > 0;
    const Eigen::Vector2d previous_position = track.object.position;
    // The pairs of an object that split or merged this scan join significant points of different
    // shapes: their displacement is the change of shape, not motion, and is left out.
    if (has_history && !reshaped_objects_[object] && object < displacements.size() &&
        displacements[object].pairs > 0)
      addDisplacement(track, displacements[object], stamp, sensor_pose);
    advanceTrack(track, object, has_history, previous_position, stamp, sensor_pose, current, position_noise);
    objects_[object] = track.object;
  }
  if (recover_lost) keepLostTracks(stamp, current);
  tracks_.swap(next_tracks_);
  return objects_;
}

WindowMotion ObjectTracker::displacementsSince(std::uint32_t object, double since) const {
  const Track& track = tracks_[object];
  return track.history.window(since, track.object.position);
}

void ObjectTracker::classify(Track& track, double stamp, bool centroid_corroborates) const {
  TrackedObject& object = track.object;
  track.history.expire(stamp, params_);
  const MotionEstimate estimate =
      track.history.classify(params_, stamp, object.position, object.first_seen, object.observations,
                             object.state, RealSupport::Always, centroid_corroborates,
                             track.intact_since);
  object.state = estimate.state;
  object.reason = estimate.reason;
  object.confidence = estimate.confidence;
  object.velocity = estimate.velocity;
  object.velocity_covariance = estimate.velocity_covariance;
  object.displacement = estimate.displacement;
  object.centroid_corroborated = estimate.centroid_corroborated;
  const WindowMotion gait = track.history.window(stamp - params_.gait_cycle_duration, object.position);
  // Sliding significant points make displacements without the centroid moving: the smaller.
  object.gait_speed = std::min(gait.speed(), gait.centroid_speed);
  object.gait_duration = gait.duration;
  object.gait_steady_speed = std::min(object.gait_speed, gait.speedWithoutLargest());
}

}  // namespace laser_moving_obstacles
