#include "laser_moving_obstacles/core/motion_detector.h"

#include <algorithm>
#include <chrono>

namespace laser_moving_obstacles {

namespace {

using Clock = std::chrono::steady_clock;

double secondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

MotionDetector::MotionDetector(const MotionDetectorParams& params)
    : params_(params), odometry_(params.odometry), tracker_(params.tracker) {}

void MotionDetector::setParams(const MotionDetectorParams& params) {
  params_ = params;
  odometry_.setParams(params.odometry);
  tracker_.setParams(params.tracker);
}

void MotionDetector::reset() {
  odometry_.reset();
  tracker_.reset();
  previous_points_.clear();
  has_previous_ = false;
}

const DetectionResult& MotionDetector::process(const ScanFeatures& features, double stamp,
                                               const std::optional<Pose2>& prior_motion) {
  result_.reset = DetectorReset::None;
  result_.skipped = false;
  if (has_previous_ && stamp == previous_stamp_) {
    result_.skipped = true;
    return result_;
  }
  if (!has_previous_) {
    result_.reset = DetectorReset::FirstScan;
  } else if (stamp < previous_stamp_) {
    reset();
    result_.reset = DetectorReset::TimeWentBackwards;
  } else if (stamp - previous_stamp_ > params_.max_scan_interval) {
    tracker_.reset();
    previous_points_.clear();
    result_.reset = DetectorReset::LongGap;
  }
  const double interval = has_previous_ ? stamp - previous_stamp_ : 0.0;

  const Clock::time_point start = Clock::now();
  result_.odometry = odometry_.update(features.points, stamp, has_previous_ ? prior_motion : std::nullopt);
  const Clock::time_point odometry_done = Clock::now();

  // Previous significant points moved into the current frame by the odometry (Fig. 21).
  const Pose2 motion = previous_pose_.inverse() * result_.odometry.pose;
  const double gate = std::min(params_.max_match_distance,
                               params_.match_distance + params_.max_object_speed * interval);
  const std::vector<SignificantPointPair>& pairs =
      matcher_.match(previous_points_, motion, features.significant_points, gate);
  const Clock::time_point correspondence_done = Clock::now();

  const std::vector<ObjectDisplacement>& displacements =
      displacement_.estimate(previous_points_, matcher_.movedPrevious(), features, pairs);
  const Clock::time_point displacement_done = Clock::now();

  result_.objects = tracker_.update(stamp, result_.odometry.pose, features, previous_points_, pairs,
                                    displacements);
  result_.moving_beams.clear();
  for (const TrackedObject& object : result_.objects) {
    if (object.state != ObstacleState::Moving) continue;
    const IndexRange& beams = features.objects[object.object].beams;
    result_.moving_beams.insert(result_.moving_beams.end(), features.segment_beams.begin() + beams.begin,
                                features.segment_beams.begin() + beams.end);
  }
  std::sort(result_.moving_beams.begin(), result_.moving_beams.end());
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
