#include "laser_moving_obstacles/core/object_tracker.h"

#include <algorithm>
#include <cmath>

namespace laser_moving_obstacles {

namespace {

/// (m/s)^2 reported for an object whose velocity has not been observed yet.
constexpr double kUnobservedVelocityVariance = 1e4;

/// Standard normal cumulative distribution.
double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// m, centroid of an object's valid beams in the sensor frame.
Eigen::Vector2d objectCentroid(const ScanFeatures& features, const ScanObject& object) {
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

}  // namespace

ObjectTracker::ObjectTracker(const ObjectTrackerParams& params) : params_(params) {}

void ObjectTracker::reset() {
  tracks_.clear();
  next_tracks_.clear();
  objects_.clear();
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

const std::vector<TrackedObject>& ObjectTracker::update(
    double stamp, const Pose2& sensor_pose, const ScanFeatures& current,
    const std::vector<SignificantPoint>& previous_points,
    const std::vector<SignificantPointPair>& pairs,
    const std::vector<ObjectDisplacement>& displacements) {
  const std::size_t object_count = current.objects.size();
  countVotes(current, previous_points, pairs);

  // Each track continues in at most one object and each object continues at most one track.
  object_track_.assign(object_count, -1);
  track_taken_.assign(tracks_.size(), 0);
  for (const Vote& vote : votes_) {
    if (object_track_[vote.object] >= 0 || track_taken_[vote.track]) continue;
    object_track_[vote.object] = static_cast<std::int32_t>(vote.track);
    track_taken_[vote.track] = 1;
  }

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
    if (origin) {
      track = tracks_[origin->track];
    } else {
      track.samples.clear();
      track.object = TrackedObject();
      track.object.first_seen = stamp;
      track.last_stamp = stamp;
    }
    track.object.id = next_id_++;
  }
  for (std::uint32_t object = 0; object < object_count; ++object) {
    if (object_track_[object] < 0) continue;
    next_tracks_[object] = std::move(tracks_[static_cast<std::size_t>(object_track_[object])]);
  }

  // Objects and tracks whose pairs point to more than one partner split or merged: their centroid
  // jumps without the object moving.
  reshaped_objects_.assign(object_count, 0);
  std::vector<std::uint8_t> reshaped_tracks(tracks_.size(), 0);
  std::vector<std::int32_t> object_partner(object_count, -1), track_partner(tracks_.size(), -1);
  for (const Vote& vote : votes_) {
    if (object_partner[vote.object] >= 0 && object_partner[vote.object] != static_cast<std::int32_t>(vote.track))
      reshaped_objects_[vote.object] = 1;
    object_partner[vote.object] = static_cast<std::int32_t>(vote.track);
    if (track_partner[vote.track] >= 0 && track_partner[vote.track] != static_cast<std::int32_t>(vote.object))
      reshaped_tracks[vote.track] = 1;
    track_partner[vote.track] = static_cast<std::int32_t>(vote.object);
  }
  for (const Vote& vote : votes_)
    if (reshaped_tracks[vote.track]) reshaped_objects_[vote.object] = 1;

  objects_.resize(object_count);
  for (std::uint32_t object = 0; object < object_count; ++object) {
    Track& track = next_tracks_[object];
    const bool has_history = track.object.observations > 0;
    const Eigen::Vector2d previous_position = track.object.position;
    if (has_history && object < displacements.size() && displacements[object].pairs > 0) {
      const ObjectDisplacement& displacement = displacements[object];
      // The paper averages every pair (eq. 15); the default takes the robust median of the real
      // pairs, so that apparent points and points wandering along curved outlines do not count.
      const Eigen::Vector2d in_sensor_frame =
          params_.mode == ClassificationMode::PaperFaithful ? displacement.mean : displacement.robust;
      // A sample is real when most of its pairs are: an object seen between two occluders has
      // one misjudged real end at most, and that end slides with the shadows.
      addSample(track, stamp, sensor_pose.rotate(in_sensor_frame),
                2 * displacement.real_pairs > displacement.pairs);
      track.samples.back().start_position = previous_position;
    }
    track.last_stamp = stamp;
    ++track.object.observations;
    track.object.object = object;
    track.object.position = sensor_pose.transform(objectCentroid(current, current.objects[object]));
    if (reshaped_objects_[object] && has_history) {
      // Re-reference the centroid history to the new shape, moved by this scan's displacement.
      const Eigen::Vector2d moved = track.samples.empty() || track.samples.back().stamp != stamp
                                        ? Eigen::Vector2d::Zero()
                                        : track.samples.back().displacement;
      const Eigen::Vector2d jump = track.object.position - (previous_position + moved);
      for (DisplacementSample& sample : track.samples) sample.start_position += jump;
    }
    classify(track, stamp);
    objects_[object] = track.object;
  }
  tracks_.swap(next_tracks_);
  return objects_;
}

void ObjectTracker::addSample(Track& track, double stamp, const Eigen::Vector2d& displacement,
                              bool real) const {
  DisplacementSample sample;
  sample.stamp = stamp;
  sample.duration = stamp - track.last_stamp;
  sample.displacement = displacement;
  sample.real = real;
  track.samples.push_back(sample);
}

double ObjectTracker::centroidSpeed(const Track& track, double duration) {
  if (track.samples.empty() || duration <= 0.0) return 0.0;
  return (track.object.position - track.samples.front().start_position).norm() / duration;
}

void ObjectTracker::expireSamples(Track& track, double stamp) const {
  std::vector<DisplacementSample>& samples = track.samples;
  std::size_t expired = 0;
  if (params_.mode == ClassificationMode::PaperFaithful) {
    const std::size_t window = static_cast<std::size_t>(std::max(1, params_.paper_window_scans));
    if (samples.size() > window) expired = samples.size() - window;
  } else {
    while (expired < samples.size() && samples[expired].stamp <= stamp - params_.window_duration)
      ++expired;
  }
  samples.erase(samples.begin(), samples.begin() + static_cast<long>(expired));
}

void ObjectTracker::classify(Track& track, double stamp) const {
  TrackedObject& object = track.object;
  expireSamples(track, stamp);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double duration = 0.0;
  std::size_t real_samples = 0;
  for (const DisplacementSample& sample : track.samples) {
    sum += sample.displacement;
    duration += sample.duration;
    if (sample.real) ++real_samples;
  }
  object.displacement = sum.norm();
  const std::size_t count = track.samples.size();
  if (count == 0 || duration <= 0.0) {
    object.velocity.setZero();
    object.velocity_covariance = Eigen::Matrix2d::Identity() * kUnobservedVelocityVariance;
    object.state = ObstacleState::Unknown;
    object.confidence = 0.f;
    return;
  }

  // Velocity over the window. The covariance of the summed displacement follows from the
  // residuals e_i of the samples about it, with their lag-1 autocovariance: when the same points
  // are matched scan after scan the displacements are differences of positions and their noise
  // cancels in the sum (C1 = -C0 / 2 gives Cov = C0), when the matched points change it does not
  // (C1 = 0 gives n C0). Never below the noise of the window's two end positions, 2 sigma^2.
  const Eigen::Vector2d velocity = sum / duration;
  Eigen::Matrix2d lag0 = Eigen::Matrix2d::Zero(), lag1 = Eigen::Matrix2d::Zero();
  Eigen::Vector2d previous_residual = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const DisplacementSample& sample = track.samples[i];
    const Eigen::Vector2d residual = sample.displacement - velocity * sample.duration;
    lag0 += residual * residual.transpose();
    if (i > 0) lag1 += 0.5 * (residual * previous_residual.transpose() + previous_residual * residual.transpose());
    previous_residual = residual;
  }
  const double position_variance = params_.position_sigma * params_.position_sigma;
  const Eigen::Matrix2d floor = 2.0 * position_variance * Eigen::Matrix2d::Identity();
  Eigen::Matrix2d sum_covariance = lag0 + 2.0 * lag1;
  // Keep it positive: no less than the floor along either principal direction.
  const double a = sum_covariance(0, 0), b = sum_covariance(0, 1), c = sum_covariance(1, 1);
  const double smallest = 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
  if (smallest < 0.0) sum_covariance -= smallest * Eigen::Matrix2d::Identity();
  sum_covariance += floor;
  object.velocity = velocity;
  object.velocity_covariance = sum_covariance / (duration * duration);

  // Standard deviation of the summed displacement along its own direction.
  const Eigen::Vector2d direction =
      object.displacement > 0.0 ? Eigen::Vector2d(sum / object.displacement) : Eigen::Vector2d(1.0, 0.0);
  const double sum_sigma = std::sqrt(std::max(direction.dot(sum_covariance * direction), 1e-12));

  if (params_.mode == ClassificationMode::PaperFaithful) {  // eq. 16
    if (object.observations < static_cast<std::uint32_t>(params_.paper_min_observations)) {
      object.state = ObstacleState::Unknown;
      object.confidence = 0.f;
      return;
    }
    const double threshold = params_.paper_displacement_threshold;
    const double moving_probability = normalCdf((object.displacement - threshold) / sum_sigma);
    const bool moving = object.displacement > threshold;
    object.state = moving ? ObstacleState::Moving : ObstacleState::Static;
    object.confidence = static_cast<float>(moving ? moving_probability : 1.0 - moving_probability);
    return;
  }

  if (stamp - object.first_seen < params_.min_observation_time) {
    object.state = ObstacleState::Unknown;
    object.confidence = 0.f;
    return;
  }
  const double speed = object.displacement / duration;
  const double speed_sigma = sum_sigma / duration;
  const bool was_moving = object.state == ObstacleState::Moving;
  const double threshold =
      was_moving ? params_.moving_speed * params_.static_speed_ratio : params_.moving_speed;
  const double real_fraction = static_cast<double>(real_samples) / static_cast<double>(count);
  // Significant points of a static object can slide along its outline (the ends of a wall seen
  // between table legs, the eccentric point of a pillar) while its centroid stays: the centroid
  // must move too.
  const bool moving = speed > threshold && real_fraction >= params_.min_real_fraction &&
                      centroidSpeed(track, duration) > threshold &&
                      (was_moving || speed > params_.min_speed_significance * speed_sigma);
  const double moving_probability = normalCdf((speed - threshold) / speed_sigma);
  object.state = moving ? ObstacleState::Moving : ObstacleState::Static;
  object.confidence = static_cast<float>(moving ? moving_probability : 1.0 - moving_probability);
}

}  // namespace laser_moving_obstacles
