#include "laser_moving_obstacles/core/motion_detector.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

namespace {

/// s, the static-surface check never compares with a scan more recent than this.
constexpr double kMinStaticSurfaceAge = 0.1;

/// Points of an object whose places the earlier scans must have seen for its free-space entry to
/// count (one beam may be a mixed pixel; docs/decisions/0018).
constexpr std::size_t kMinFreeSpaceEntryPoints = 2;

/// With fewer points checked than this, the entry must have been seen in the scan before too.
constexpr std::size_t kFreeSpaceEntryPointsInOneScan = 3;

/// Points of an object checked for its free-space entry at most, spread over it.
constexpr std::size_t kMaxFreeSpaceEntryPoints = 8;

/// The scan compared for a free-space entry is at most this many times free_space_entry_age older:
/// the odometry between scans far apart errs by more than the tolerance.
constexpr double kFreeSpaceEntryMaxAgeRatio = 2.0;

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

std::size_t DetectionResult::visibleMovingObstacles() const {
  std::size_t moving = 0;
  for (const TrackedObject& object : objects) moving += object.state == ObstacleState::Moving;
  for (const TrackedPerson& person : people) {
    std::size_t moving_parts = 0;
    for (const std::uint32_t i : person.parts) moving_parts += objects[i].state == ObstacleState::Moving;
    moving -= moving_parts;
    moving += person.track.state == ObstacleState::Moving && !person.parts.empty();
  }
  return moving;
}

MotionDetector::MotionDetector(const MotionDetectorParams& params)
    : params_(params), odometry_(params.odometry), tracker_(params.tracker), groups_(params.groups) {}

void MotionDetector::setParams(const MotionDetectorParams& params) {
  params_ = params;
  odometry_.setParams(params.odometry);
  tracker_.setParams(params.tracker);
  groups_.setParams(params.groups);
}

void MotionDetector::reset() {
  odometry_.reset();
  forgetTracks();
  has_previous_ = false;
}

void MotionDetector::forgetTracks() {
  tracker_.reset();
  groups_.reset();
  static_surfaces_.reset();
  motion_support_.reset();
  hidden_.reset();
  confirmation_.reset();
  previous_points_.clear();
  free_space_entries_.clear();
  previous_free_space_entries_.clear();
  reported_entries_.clear();
  previous_reported_entries_.clear();
}

// A MOVING object lying where a recent scan (the one it has moved twice the tolerance away from at
// its speed) saw a surface is STATIC, unless one gait cycle earlier its place was free: a leg
// standing between two steps (docs/decisions/0017).
void MotionDetector::checkStaticSurfaces(const ScanFeatures& features, double stamp, bool group_members) {
  const MotionClassificationParams& rules = params_.tracker;
  const Pose2 sensor_from_fixed = result_.odometry.pose.inverse();
  for (TrackedObject& object : result_.objects) {
    if (object.state != ObstacleState::Moving || object.moving_with_group != group_members) continue;
    const ScanObject& scan_object = features.objects[object.object];
    const double range = sensor_from_fixed.transform(object.position).norm();
    const double tolerance =
        params_.static_surface_tolerance + 3.0 * std::sqrt(2.0) * params_.range_noise.sigma(range);
    const double speed = object.velocity.norm();
    const double window = rules.window_duration;
    const double age = std::min(window, std::max(kMinStaticSurfaceAge, speed > 0.0 ? 2.0 * tolerance / speed : window));
    // Empty where unknown (hidden, invalid beams, out of view).
    const auto on_surface_seen = [&](double seconds) {
      return static_surfaces_.fractionOnSurfaceSeenBefore(features, scan_object, result_.odometry.pose, stamp,
                                                          seconds, params_.static_surface_tolerance,
                                                          params_.range_noise);
    };
    // An object MOVING by its own points is STATIC where a surface was seen recently, unless its
    // place was seen free one gait cycle earlier (a leg standing between two steps). A member
    // MOVING with its group needs its place seen free one gait cycle earlier.
    if (!group_members) {
      const std::optional<double> recently = on_surface_seen(age);
      if (!recently || *recently < params_.static_surface_fraction) continue;
    }
    const std::optional<double> gait_cycle_before = on_surface_seen(rules.gait_cycle_duration);
    if (!gait_cycle_before || *gait_cycle_before >= params_.static_surface_fraction) {
      object.state = ObstacleState::Static;
      object.reason = StateReason::StaticSurface;
    }
  }
}

// A track older than the scans compared that now lies where they saw through has moved there
// (docs/decisions/0018), if its matched points moved at all since. The report is for this scan;
// a track so reported stays MOVING for free_space_entry_age while faster than moving_speed.
void MotionDetector::reportFreeSpaceEntries(const ScanFeatures& features, double stamp) {
  previous_free_space_entries_.swap(free_space_entries_);
  free_space_entries_.clear();
  if (!(params_.free_space_entry_fraction <= 1.0)) return;
  reported_entries_.clear();
  FreeSpaceEntryCriteria entry;
  entry.age = params_.free_space_entry_age;
  entry.max_age = kFreeSpaceEntryMaxAgeRatio * params_.free_space_entry_age;
  entry.tolerance = params_.static_surface_tolerance;
  entry.noise = params_.range_noise;
  entry.fraction = params_.free_space_entry_fraction;
  entry.min_checked = kMinFreeSpaceEntryPoints;
  entry.max_checks = kMaxFreeSpaceEntryPoints;
  for (TrackedObject& object : result_.objects) {
    const auto entered = std::find_if(previous_reported_entries_.begin(), previous_reported_entries_.end(),
                                      [&](const ReportedEntry& entry) { return entry.id == object.id; });
    if (object.state != ObstacleState::Moving && entered != previous_reported_entries_.end() &&
        within(stamp - entered->since, params_.free_space_entry_age) &&
        object.velocity.norm() > params_.tracker.moving_speed) {
      object.state = ObstacleState::Moving;
      object.reason = StateReason::FreeSpaceEntry;
      reported_entries_.push_back(*entered);
      continue;
    }
    if (object.state == ObstacleState::Moving) continue;
    const ScanObject& scan_object = features.objects[object.object];
    if (features.cutByScanEdge(scan_object)) continue;  // a turning sensor shows more or less of it
    const std::size_t points =
        static_surfaces_.freeSpaceEntryCheckedPoints(features, scan_object, result_.odometry.pose, stamp, entry);
    if (points == 0) continue;
    // Nothing enters space seen empty without moving: a track whose matched points were measured
    // to stay put since the scan compared is where it was, and what lies in that space now is a
    // return that scan missed (a surface the scan plane grazes, an edge seen whole at last). A
    // track that split or merged since has no such measurement and is not held back.
    const double compared = static_surfaces_.stampOlderThan(stamp, params_.free_space_entry_age);
    const auto index = static_cast<std::uint32_t>(&object - result_.objects.data());
    const WindowMotion moved = tracker_.displacementsSince(index, compared);
    if (moved.count > 0 && moved.sum.norm() < params_.static_surface_tolerance) continue;
    // One that split or merged since stands where its displacements over a whole window, through
    // the split, measured it STATIC.
    if (moved.count == 0 && object.state == ObstacleState::Static && object.reason == StateReason::Displacement &&
        reaches(stamp - object.first_seen, params_.tracker.window_duration))
      continue;
    free_space_entries_.push_back(object.id);  // a young track's entry confirms the next scan's
    if (!exceeds(stamp - object.first_seen, params_.free_space_entry_age)) continue;
    if (points >= kFreeSpaceEntryPointsInOneScan ||
        std::find(previous_free_space_entries_.begin(), previous_free_space_entries_.end(), object.id) !=
            previous_free_space_entries_.end()) {
      object.state = ObstacleState::Moving;
      object.reason = StateReason::FreeSpaceEntry;
      reported_entries_.push_back({object.id, stamp});
    }
  }
  previous_reported_entries_.swap(reported_entries_);
}

// A part of a MOVING person is on something moving, whatever its own state.
void MotionDetector::collectMovingBeams(const ScanFeatures& features) {
  result_.moving_beams.clear();
  const auto addBeams = [&](const TrackedObject& object) {
    const IndexRange& beams = features.objects[object.object].beams;
    result_.moving_beams.insert(result_.moving_beams.end(), features.segment_beams.begin() + beams.begin,
                                features.segment_beams.begin() + beams.end);
  };
  for (const TrackedPerson& person : result_.people) {
    if (person.track.state != ObstacleState::Moving) continue;
    for (const std::uint32_t i : person.parts)
      if (result_.objects[i].state != ObstacleState::Moving) addBeams(result_.objects[i]);
  }
  for (const TrackedObject& object : result_.objects)
    if (object.state == ObstacleState::Moving) addBeams(object);
  std::sort(result_.moving_beams.begin(), result_.moving_beams.end());
}

DetectorReset MotionDetector::restartIfNeeded(double stamp) {
  if (!has_previous_) return DetectorReset::FirstScan;
  if (stamp < previous_stamp_) {
    reset();
    return DetectorReset::TimeWentBackwards;
  }
  if (stamp - previous_stamp_ > params_.max_scan_interval) {
    forgetTracks();
    return DetectorReset::LongGap;
  }
  return DetectorReset::None;
}

// The default rule's evidence after the tracks' own classification, in the order of detection.md's
// "Why an object has its state".
void MotionDetector::addEvidence(const ScanFeatures& features, double stamp) {
  reportFreeSpaceEntries(features, stamp);
  checkStaticSurfaces(features, stamp, false);
  groups_.update(stamp, features, params_.tracker, result_.objects, tracker_.ids());
  checkStaticSurfaces(features, stamp, true);
  const ScanVisibility visibility(features, result_.odometry.pose);
  result_.hidden_objects = hidden_.update(stamp, result_.objects, params_.hidden, &visibility);
  assemblePeople(groups_.people(), result_.objects, result_.hidden_objects, params_.groups.max_span,
                 result_.people);
  const double unseen_memory =
      std::max({params_.tracker.gait_cycle_duration, params_.tracker.lost_track_memory, params_.hidden.memory});
  confirmation_.update(stamp, params_.moving_confirmation_time, unseen_memory, result_.people, result_.objects,
                       result_.hidden_objects);
}

const DetectionResult& MotionDetector::process(const ScanFeatures& features, double stamp,
                                               const std::optional<Pose2>& prior_motion) {
  // The pipeline refuses non-finite stamps and priors before they reach the core.
  assert(std::isfinite(stamp));
  assert(!prior_motion || (std::isfinite(prior_motion->x) && std::isfinite(prior_motion->y) &&
                           std::isfinite(prior_motion->yaw)));
  result_.reset = DetectorReset::None;
  result_.skipped = false;
  if (has_previous_ && stamp == previous_stamp_) {
    result_.skipped = true;
    return result_;
  }
  result_.reset = restartIfNeeded(stamp);
  const double interval = has_previous_ ? stamp - previous_stamp_ : 0.0;

  const Clock::time_point start = Clock::now();
  result_.odometry = odometry_.update(features.points, stamp, has_previous_ ? prior_motion : std::nullopt);
  const Clock::time_point odometry_done = Clock::now();

  // Previous significant points moved into the current frame by the odometry (Fig. 21).
  const Pose2 motion = previous_pose_.inverse() * result_.odometry.pose;
  const double gate = std::min(params_.max_match_distance,
                               params_.match_distance + params_.tracker.max_object_speed * interval);
  const PointRoles roles =
      params_.tracker.mode == ClassificationMode::PaperFaithful ? PointRoles::Any : PointRoles::Same;
  const std::vector<SignificantPointPair>& pairs =
      matcher_.match(previous_points_, motion, features.significant_points, gate, roles);
  const Clock::time_point correspondence_done = Clock::now();

  const std::vector<std::uint8_t>& current_support =
      motion_support_.update(features, stamp, result_.odometry.pose, params_.tracker.window_duration,
                             maxShadowSpeed(params_.tracker), params_.range_noise);
  const std::vector<ObjectDisplacement>& displacements =
      displacement_.estimate(previous_points_, matcher_.movedPrevious(), features, pairs,
                             &motion_support_.previous(), &current_support);
  const Clock::time_point displacement_done = Clock::now();

  result_.objects = tracker_.update(stamp, result_.odometry.pose, features, previous_points_, pairs,
                                    displacements);
  if (params_.tracker.mode == ClassificationMode::RateIndependent) {
    addEvidence(features, stamp);
  } else {
    groups_.reset();  // eq. 16 classifies objects alone
    hidden_.reset();
    confirmation_.reset();
    result_.hidden_objects.clear();
    result_.people.clear();
  }
  const double memory = std::max({params_.tracker.window_duration, params_.tracker.gait_cycle_duration,
                                  kFreeSpaceEntryMaxAgeRatio * params_.free_space_entry_age});
  static_surfaces_.remember(stamp, result_.odometry.pose, features, memory);
  collectMovingBeams(features);
  const Clock::time_point tracking_done = Clock::now();

  result_.stamp = stamp;
  result_.timings.odometry = secondsBetween(start, odometry_done);
  result_.timings.correspondence = secondsBetween(odometry_done, correspondence_done);
  result_.timings.displacement = secondsBetween(correspondence_done, displacement_done);
  result_.timings.tracking = secondsBetween(displacement_done, tracking_done);

  previous_points_ = features.significant_points;
  previous_pose_ = result_.odometry.pose;
  previous_stamp_ = stamp;
  has_previous_ = true;
  return result_;
}

}  // namespace laser_moving_obstacles
