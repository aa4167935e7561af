#include "laser_moving_obstacles/ros/scan_pipeline.h"

#include <cmath>
#include <exception>

#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/transform_check.h"

namespace laser_moving_obstacles {

namespace {

/// The detection's parameters, with the scanner's noise taken from the perception's.
MotionDetectorParams detectionParams(const DetectorParams& params) {
  MotionDetectorParams detection = params.detection;
  detection.range_noise = params.perception.noise;
  return detection;
}

}  // namespace

ScanPipeline::ScanPipeline(const DetectorParams& params, const PipelineSettings& settings)
    : params_(params), settings_(settings), perception_(params.perception), detector_(detectionParams(params)),
      body_mask_(params.perception.body_mask) {
  frames_.fixed_frame = settings_.odom_frame;
  frames_.base_frame = settings_.base_frame;
}

void ScanPipeline::setParams(const DetectorParams& params) {
  params_ = params;
  perception_.setParams(params.perception);
  detector_.setParams(detectionParams(params));
  const bool was_learned = body_mask_.learned();
  body_mask_.setParams(params.perception.body_mask);
  if (was_learned && !body_mask_.learned()) perception_.setBodyRanges({});
}

void ScanPipeline::learnBody(const ScanView& scan) {
  const bool first = !body_mask_.learned();
  if (body_mask_.observe(scan, detector_.result().odometry.pose, params_.perception.noise)) {
    perception_.setBodyRanges(body_mask_.bodyRanges());
    notes_.body_masked = body_mask_.describe(scan.geometry());
    notes_.body_mask_first = first;
  }
}

void ScanPipeline::forgetBody() {
  body_mask_.reset();
  perception_.setBodyRanges({});
}

void ScanPipeline::reset() {
  detector_.reset();
  // The odometry starts over at the origin: the body's window of motion starts over with it.
  body_mask_.restartWindow();
  started_ = false;
  restarting_ = false;
  anchored_to_wheel_odometry_ = false;
  start_base_pose_ = Pose2();
  previous_wheel_sensor_pose_.reset();
  previous_stamp_ = ros::Time();
  interval_ = 0.0;
}

void ScanPipeline::restartFromCurrentBasePose() {
  const Pose2 base_pose = frames_.basePose(detector_.result());
  const bool anchored = anchored_to_wheel_odometry_;
  reset();
  start_base_pose_ = base_pose;
  anchored_to_wheel_odometry_ = anchored;
  restarting_ = true;
}

std::optional<geometry_msgs::Transform> ScanPipeline::lookup(const tf2::BufferCore& tf, const std::string& target,
                                                            const std::string& source, const ros::Time& stamp) {
  geometry_msgs::Transform transform;
  try {
    // Asked first: a robot without wheel odometry would otherwise throw and catch on every scan.
    if (!tf.canTransform(target, source, stamp)) return std::nullopt;
    transform = tf.lookupTransform(target, source, stamp).transform;
  } catch (const std::exception&) {
    // A stamp so far from TF's that tf2's duration arithmetic throws.
    return std::nullopt;
  }
  const std::string problem = describeTransformProblem(transform);
  if (problem.empty()) return transform;
  notes_.bad_transform = target + " -> " + source + ": " + problem;
  return std::nullopt;
}

void ScanPipeline::noticeChanges(const sensor_msgs::LaserScan& scan, const std::string& frame) {
  if (!started_) return;
  notes_.frame_changed = frame != frames_.sensor_frame;
  notes_.size_changed = scan.ranges.size() != previous_size_;
  if (notes_.frame_changed || notes_.size_changed) forgetBody();  // another scanner, or another geometry
  if (scan.header.stamp < previous_stamp_) {
    // A bag looping or a clock reset: odometry and tracks start over.
    notes_.time_went_backwards = true;
    reset();
  }
}

void ScanPipeline::updateMounting(const tf2::BufferCore& tf, const std::string& frame) {
  if (started_ && !notes_.frame_changed && mounting_known_) return;
  const std::optional<geometry_msgs::Transform> mounting = lookup(tf, settings_.base_frame, frame, ros::Time(0));
  notes_.no_mounting = !mounting;
  if (started_ && (notes_.frame_changed || mounting)) {
    // Another sensor frame, or the mounting just found: the key scan and the tracks belong to
    // the old sensor pose. Start over from base_frame's current pose, so laser_odom and TF stay
    // continuous.
    notes_.mounting_found = !notes_.frame_changed;
    restartFromCurrentBasePose();
    forgetBody();  // the beams may now be read in the other order (upside down)
  }
  frames_.sensor_frame = frame;
  // Upside down, the planar mounting is that of the frame turned upright, whose x axis (and so
  // yaw) is the scanner's.
  frames_.base_from_sensor = mounting ? toPose2(*mounting) : Pose2();
  frames_.sensor_upside_down = mounting && isUpsideDown(*mounting);
  mounting_known_ = mounting.has_value();
}

std::optional<Pose2> ScanPipeline::wheelSensorPose(const tf2::BufferCore& tf, const ros::Time& stamp,
                                                   bool wheel_odometry_allowed) {
  if (!settings_.use_wheel_odometry || !wheel_odometry_allowed) return std::nullopt;
  std::optional<Pose2> wheel_sensor_pose;
  const std::optional<geometry_msgs::Transform> base = lookup(tf, settings_.odom_frame, settings_.base_frame, stamp);
  if (base) wheel_sensor_pose = toPose2(*base) * frames_.base_from_sensor;
  notes_.no_wheel_prior = !base;
  return wheel_sensor_pose;
}

void ScanPipeline::placeOrigin(const std::optional<Pose2>& wheel_sensor_pose) {
  // Place the core's origin (the sensor at the first scan) in the fixed frame: where wheel
  // odometry says the sensor is, or with base_frame where it was last (the fixed frame's origin
  // on the very first scan). A restart keeps base_frame where it was: re-anchoring to the
  // wheels would make the pose jump by their accumulated difference from the laser.
  if (!restarting_) anchored_to_wheel_odometry_ = wheel_sensor_pose.has_value();
  frames_.fixed_from_origin = restarting_ || !wheel_sensor_pose ? start_base_pose_ * frames_.base_from_sensor
                                                                : *wheel_sensor_pose;
  restarting_ = false;
}

void ScanPipeline::finishScan(const sensor_msgs::LaserScan& scan, const DetectionResult& result,
                              const std::optional<Pose2>& wheel_sensor_pose) {
  // In the message's beam order, still ascending.
  moving_beams_.clear();
  if (orientation_.reversed) {
    for (auto beam = result.moving_beams.rbegin(); beam != result.moving_beams.rend(); ++beam)
      moving_beams_.push_back(orientation_.messageBeam(*beam, scan.ranges.size()));
  } else {
    moving_beams_ = result.moving_beams;
  }
  notes_.wheel_prior_refused = result.odometry.prior_refused;
  // In seconds of double: ros::Duration throws beyond 2^31 s.
  interval_ = started_ ? scan.header.stamp.toSec() - previous_stamp_.toSec() : 0.0;
  started_ = true;
  previous_stamp_ = scan.header.stamp;
  previous_size_ = scan.ranges.size();
  if (wheel_sensor_pose) {
    previous_wheel_sensor_pose_ = wheel_sensor_pose;
    wheel_anchor_pose_ = result.odometry.pose;
  }
}

bool ScanPipeline::process(const sensor_msgs::LaserScan& scan, const tf2::BufferCore& tf,
                           bool wheel_odometry_allowed) {
  notes_ = PipelineNotes();
  notes_.skipped = describeLaserScanProblem(scan);
  if (!notes_.skipped.empty()) return false;

  const std::string frame = withoutLeadingSlash(scan.header.frame_id);
  notes_.angles_disagree = announcedBeamCount(scan) != static_cast<long>(scan.ranges.size());
  noticeChanges(scan, frame);
  // The mounting: static in practice, looked up at the latest time, and again on every scan while
  // TF lacks it (a static transform may arrive after the first scans).
  updateMounting(tf, frame);

  // Wheel odometry of the sensor at this scan's stamp, when wanted and in TF.
  const std::optional<Pose2> wheel_sensor_pose = wheelSensorPose(tf, scan.header.stamp, wheel_odometry_allowed);
  std::optional<Pose2> prior;
  if (wheel_sensor_pose && previous_wheel_sensor_pose_) {
    // The wheels' increment since they were last seen, from where the laser odometry was then,
    // as a motion since the previous scan (the same thing when they were seen there).
    const Pose2 previous_pose = detector_.result().odometry.pose;
    prior = previous_pose.inverse() * wheel_anchor_pose_ * previous_wheel_sensor_pose_->inverse() *
            *wheel_sensor_pose;
  }
  if (!started_) placeOrigin(wheel_sensor_pose);

  // The core reads the beams counter-clockwise about an upward axis.
  orientation_ = orientationOf(scan, frames_.sensor_upside_down);
  const ScanView view = viewOf(scan, orientation_, reversed_ranges_);
  perception_.process(view);
  const DetectionResult& result = detector_.process(perception_.features(), scan.header.stamp.toSec(), prior);
  if (result.skipped) {
    notes_.skipped = "same stamp as the previous scan";
    return false;
  }
  learnBody(view);
  finishScan(scan, result, wheel_sensor_pose);
  return true;
}

MovingObstacleArrayPtr ScanPipeline::makeObstacles(const ros::Time& stamp) const {
  return makeObstacleArray(perception_.features(), detector_.result(), frames_, stamp);
}

nav_msgs::OdometryPtr ScanPipeline::makeOdometry(const ros::Time& stamp) const {
  return makeLaserOdometry(detector_.result(), frames_, stamp, interval_);
}

std::vector<std::uint32_t> ScanPipeline::staticBeams() const {
  const ScanFeatures& features = perception_.features();
  const std::size_t count = features.points.size();
  std::vector<bool> on_surface(count, false);  // in message order
  for (std::uint32_t beam = 0; beam < count; ++beam) {
    const bool valid = features.beam_status.size() != count || features.beam_status[beam] == BeamStatus::Valid;
    on_surface[orientation_.messageBeam(beam, count)] = valid && std::isfinite(features.points[beam].x());
  }
  for (std::uint32_t beam : moving_beams_) {
    if (beam < count) on_surface[beam] = false;
  }
  std::vector<std::uint32_t> beams;
  for (std::uint32_t beam = 0; beam < count; ++beam) {
    if (on_surface[beam]) beams.push_back(beam);
  }
  return beams;
}

}  // namespace laser_moving_obstacles
