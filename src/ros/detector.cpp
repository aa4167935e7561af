#include "laser_moving_obstacles/ros/detector.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <boost/any.hpp>
#include <exception>
#include <type_traits>
#include <vector>

#include "laser_moving_obstacles/ros/detector_parameters.h"
#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/scan_markers.h"

namespace laser_moving_obstacles {

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

/// s of steady time between two calls of the diagnostics' update without scans.
constexpr double kDiagnosticsTimerPeriod = 0.5;
/// The scans are late when none arrived for this many of their intervals, and at least this long.
constexpr double kStaleScanIntervals = 5.0;
constexpr double kMinStaleScanSeconds = 1.0;

}  // namespace

Detector::Detector(ros::NodeHandle nh, ros::NodeHandle private_nh, std::string name)
    : nh_(nh), private_nh_(private_nh), name_(std::move(name)), diagnostics_(nh, private_nh, name_) {
  DetectorParams params = loadDetectorParams(private_nh_);
  const std::string problem = describeDetectorParamsProblem(params);
  if (!problem.empty()) {
    ROS_ERROR("[%s] invalid parameter %s; using the defaults for every detector parameter", name_.c_str(),
              problem.c_str());
    params = DetectorParams();
  }
  PipelineSettings settings;
  private_nh_.param("odom_frame", settings.odom_frame, settings.odom_frame);
  private_nh_.param("base_frame", settings.base_frame, settings.base_frame);
  private_nh_.param("use_wheel_odometry", settings.use_wheel_odometry, settings.use_wheel_odometry);
  settings.odom_frame = withoutLeadingSlash(settings.odom_frame);
  settings.base_frame = withoutLeadingSlash(settings.base_frame);
  private_nh_.param("publish_tf", publish_tf_, publish_tf_);
  private_nh_.param("tf_ownership_wait", tf_ownership_wait_, tf_ownership_wait_);
  private_nh_.param("marker_lifetime", marker_lifetime_, marker_lifetime_);
  if (!(marker_lifetime_ >= 0.0)) marker_lifetime_ = 0.5;
  if (!(tf_ownership_wait_ >= 0.0)) tf_ownership_wait_ = 0.5;
  if (!publish_tf_) tf_owner_ = TfOwner::Other;
  pipeline_ = std::make_unique<ScanPipeline>(params, settings);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);

  reconfigure_server_ = std::make_unique<dynamic_reconfigure::Server<DetectorConfig>>(private_nh_);
  reconfigure_server_->setCallback(
      [this](DetectorConfig& config, std::uint32_t level) { reconfigure(config, level); });

  diagnostics_.setHardwareID(name_);
  diagnostics_.add("moving obstacle detector", this, &Detector::diagnose);

  // Advertise before subscribing, so the first scan's results have somewhere to go.
  obstacles_publisher_ = nh_.advertise<MovingObstacleArray>("moving_obstacles", 10);
  odometry_publisher_ = nh_.advertise<nav_msgs::Odometry>("laser_odom", 10);
  static_scan_publisher_ = nh_.advertise<sensor_msgs::LaserScan>("scan_static", 10);
  markers_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("markers", 5);
  scan_subscriber_ = nh_.subscribe("scan", 5, &Detector::scanCallback, this);
  diagnostics_timer_ = nh_.createSteadyTimer(ros::WallDuration(kDiagnosticsTimerPeriod),
                                             &Detector::diagnosticsTimerCallback, this);
}

void Detector::diagnosticsTimerCallback(const ros::SteadyTimerEvent& /*event*/) {
  std::lock_guard<std::mutex> lock(pipeline_mutex_);
  try {
    diagnostics_.update();  // publishes once per the updater's period, the only place it is called
  } catch (const std::exception& error) {
    ROS_ERROR_THROTTLE(5.0, "[%s] diagnostics: %s", name_.c_str(), error.what());
  } catch (...) {
    ROS_ERROR_THROTTLE(5.0, "[%s] diagnostics: unknown error", name_.c_str());
  }
}

void Detector::reconfigure(DetectorConfig& config, std::uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(pipeline_mutex_);
  DetectorParams params = pipeline_->params();
  for (const DetectorConfig::AbstractParamDescriptionConstPtr& description : DetectorConfig::__getParamDescriptions__()) {
    boost::any value;
    description->getValue(config, value);
    forEachParameter(params, [&](const char* name, auto& field) {
      if (description->name != name) return;
      using Field = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<Field, bool>) {
        field = boost::any_cast<bool>(value);
      } else if constexpr (std::is_floating_point_v<Field>) {
        field = boost::any_cast<double>(value);
      } else {
        field = static_cast<Field>(std::max(0, boost::any_cast<int>(value)));
      }
    });
  }
  const std::string problem = describeDetectorParamsProblem(params);
  if (!problem.empty()) {
    ROS_ERROR("[%s] reconfiguration refused: %s", name_.c_str(), problem.c_str());
    return;
  }
  pipeline_->setParams(params);
}

void Detector::scanCallback(const sensor_msgs::LaserScan::ConstPtr& scan) {
  std::lock_guard<std::mutex> lock(pipeline_mutex_);
  last_scan_arrival_ = ros::SteadyTime::now();
  try {
    processScan(*scan);
  } catch (const std::exception& error) {
    ++skipped_;
    ROS_ERROR_THROTTLE(5.0, "[%s] scan at %.3f skipped: %s", name_.c_str(), scan->header.stamp.toSec(),
                       error.what());
  } catch (...) {
    ++skipped_;
    ROS_ERROR_THROTTLE(5.0, "[%s] scan at %.3f skipped: unknown error", name_.c_str(),
                       scan->header.stamp.toSec());
  }
}

void Detector::decideTfOwnership(const ros::Time& stamp) {
  if (tf_owner_ != TfOwner::Undecided) return;
  const PipelineSettings& settings = pipeline_->settings();
  if (tf_buffer_.canTransform(settings.odom_frame, settings.base_frame, ros::Time(0))) {
    tf_owner_ = TfOwner::Other;
    ROS_INFO("[%s] %s -> %s is published by another node: using it as the odometry prior and not "
             "publishing it", name_.c_str(), settings.odom_frame.c_str(), settings.base_frame.c_str());
    return;
  }
  if (first_stamp_.isZero() || stamp < first_stamp_) first_stamp_ = stamp;  // also after a time jump back
  if ((stamp - first_stamp_).toSec() >= tf_ownership_wait_) {
    tf_owner_ = TfOwner::Us;
    ROS_INFO("[%s] no %s -> %s from another node: publishing the laser odometry on TF", name_.c_str(),
             settings.odom_frame.c_str(), settings.base_frame.c_str());
  }
}

void Detector::logNotes(const sensor_msgs::LaserScan& scan) {
  const PipelineNotes& notes = pipeline_->notes();
  const PipelineSettings& settings = pipeline_->settings();
  const char* name = name_.c_str();
  if (!notes.skipped.empty() && skip_warnings_.shouldLog(notes.skipped)) {
    ROS_WARN("[%s] scan at %.3f skipped: %s", name, scan.header.stamp.toSec(), notes.skipped.c_str());
  }
  if (notes.time_went_backwards) {
    ROS_WARN("[%s] time went backwards (scan at %.3f): odometry and tracks start over", name,
             scan.header.stamp.toSec());
  }
  if (notes.frame_changed) {
    ROS_WARN("[%s] scan frame changed to '%s': odometry and tracks start over from the current pose", name,
             pipeline_->frames().sensor_frame.c_str());
  }
  if (notes.mounting_found) {
    ROS_INFO("[%s] found TF %s -> %s: odometry and tracks start over from the current pose", name,
             settings.base_frame.c_str(), pipeline_->frames().sensor_frame.c_str());
  }
  if (!notes.bad_transform.empty() && transform_warnings_.shouldLog()) {
    ROS_WARN("[%s] refused a corrupt transform, treated as missing: %s", name, notes.bad_transform.c_str());
  }
  if (notes.wheel_prior_refused && refused_prior_warnings_.shouldLog()) {
    ROS_WARN("[%s] wheel odometry (TF %s -> %s) moved faster than the robot can at %.3f: ignored for "
             "this scan", name, settings.odom_frame.c_str(), settings.base_frame.c_str(), scan.header.stamp.toSec());
  }
  if (!notes.body_masked.empty()) {
    if (notes.body_mask_first) {
      ROS_INFO("[%s] learned the robot's own body in scan frame %s: %s; returns there are ignored", name,
               pipeline_->frames().sensor_frame.c_str(), notes.body_masked.c_str());
    } else {
      ROS_DEBUG("[%s] robot body mask renewed: %s", name, notes.body_masked.c_str());
    }
  }
  if (notes.size_changed) ROS_WARN("[%s] scan size changed to %zu beams", name, scan.ranges.size());
  if (notes.angles_disagree && angle_warnings_.shouldLog()) {
    ROS_WARN("[%s] scans have %zu ranges but their angle fields announce %ld; using angle_min and "
             "angle_increment", name, scan.ranges.size(), announcedBeamCount(scan));
  }
  if (notes.no_mounting && mounting_warnings_.shouldLog(pipeline_->frames().sensor_frame)) {
    ROS_WARN("[%s] no TF %s -> %s: assuming the scanner at %s's origin", name, settings.base_frame.c_str(),
             pipeline_->frames().sensor_frame.c_str(), settings.base_frame.c_str());
  }
  if (notes.no_wheel_prior && tf_owner_ == TfOwner::Other && prior_warnings_.shouldLog()) {
    ROS_WARN("[%s] no TF %s -> %s at %.3f: laser odometry with a constant-velocity guess",
             name, settings.odom_frame.c_str(), settings.base_frame.c_str(), scan.header.stamp.toSec());
  }
}

void Detector::countDropped(const sensor_msgs::LaserScan& scan) {
  // Drivers number their scans; a forward gap of a few thousand at most is scans lost on the way
  // (a larger one, or one backwards, is a restarted driver or a replayed bag).
  constexpr std::uint32_t kMaxGap = 10000;
  if (last_seq_ && scan.header.seq > *last_seq_ && scan.header.seq - *last_seq_ <= kMaxGap) {
    const std::size_t lost = scan.header.seq - *last_seq_ - 1;
    dropped_ += lost;
    if (lost > 0 && dropped_warnings_.shouldLog()) {
      ROS_WARN("[%s] %zu scans before seq %u never reached the detector (queue full or network); %zu in all",
               name_.c_str(), lost, scan.header.seq, dropped_);
    }
  }
  last_seq_ = scan.header.seq;
}

void Detector::processScan(const sensor_msgs::LaserScan& scan) {
  const auto start = std::chrono::steady_clock::now();
  countDropped(scan);
  decideTfOwnership(scan.header.stamp);
  const bool processed = pipeline_->process(scan, tf_buffer_, tf_owner_ != TfOwner::Us);
  bad_transforms_ += !pipeline_->notes().bad_transform.empty();
  refused_priors_ += pipeline_->notes().wheel_prior_refused;
  if (pipeline_->notes().time_went_backwards) {
    tf_buffer_.clear();  // its history belongs to the other timeline
    scan_stamps_.clear();
  }
  logNotes(scan);
  if (!processed) {
    ++skipped_;
    return;
  }
  publish(scan);

  ++scans_;
  const OdometryEstimate& odometry = pipeline_->result().odometry;
  fallbacks_ += isFallback(odometry.status);
  overruled_priors_ += odometry.prior_overruled;
  wheel_drift_ = odometry.wheel_drift;
  last_odometry_status_ = describe(odometry.status);
  last_goodness_ = odometry.goodness;
  processing_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  scan_stamps_.push_back(scan.header.stamp.toSec());
  if (processing_ms_.size() > 100) processing_ms_.pop_front();
  if (scan_stamps_.size() > 100) scan_stamps_.pop_front();
}

void Detector::publish(const sensor_msgs::LaserScan& scan) {
  const ros::Time& stamp = scan.header.stamp;
  const MovingObstacleArrayPtr obstacles = pipeline_->makeObstacles(stamp);
  obstacles_publisher_.publish(obstacles);
  odometry_publisher_.publish(pipeline_->makeOdometry(stamp));

  if (tf_owner_ == TfOwner::Us) {
    const DetectorFrames& frames = pipeline_->frames();
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = frames.fixed_frame;
    transform.child_frame_id = frames.base_frame;
    transform.transform = toTransformMessage(frames.basePose(pipeline_->result()));
    tf_broadcaster_.sendTransform(transform);
  }
  if (static_scan_publisher_.getNumSubscribers() > 0) {
    static_scan_publisher_.publish(makeStaticScan(scan, pipeline_->movingBeams()));
  }
  if (markers_publisher_.getNumSubscribers() > 0) {
    std_msgs::Header header = scan.header;
    header.frame_id = pipeline_->frames().sensor_frame;
    visualization_msgs::MarkerArrayPtr markers = makeScanMarkers(pipeline_->features(), header, marker_lifetime_,
                                                                   pipeline_->frames().sensor_upside_down);
    appendObstacleMarkers(*obstacles, marker_lifetime_, *markers, obstacle_marker_ids_);
    markers_publisher_.publish(markers);
  }
}

void Detector::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const std::vector<double> times(processing_ms_.begin(), processing_ms_.end());
  const double rate = scan_stamps_.size() >= 2 && scan_stamps_.back() > scan_stamps_.front()
                          ? (scan_stamps_.size() - 1) / (scan_stamps_.back() - scan_stamps_.front())
                          : 0.0;
  const double since_last_scan = (ros::SteadyTime::now() - last_scan_arrival_).toSec();
  if (scans_ == 0) {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no scan processed yet");
  } else if (since_last_scan > std::max(kMinStaleScanSeconds, kStaleScanIntervals / std::max(rate, 1e-3))) {
    char summary[64];
    std::snprintf(summary, sizeof(summary), "no scan for %.1f s", since_last_scan);
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, summary);
  } else if (fallbacks_ > 0 && last_odometry_status_ != "ok") {
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "laser odometry: " + last_odometry_status_);
  } else {
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
  }
  status.add("scan rate (Hz)", rate);
  status.add("processing time, median of the last 100 scans (ms)", median(times));
  status.add("scans processed", scans_);
  status.add("scans skipped", skipped_);
  status.add("laser odometry", last_odometry_status_);
  status.add("ICP goodness", last_goodness_);
  status.add("odometry fallbacks", fallbacks_);
  status.add("wheel motions overruled by ICP", overruled_priors_);
  status.add("wheel odometry drift", describe(wheel_drift_));
  status.add("scans dropped before the detector", dropped_);
  status.add("corrupt transforms refused", bad_transforms_);
  status.add("implausible wheel priors refused", refused_priors_);
  status.add("TF owner", tf_owner_ == TfOwner::Us ? "this node" : tf_owner_ == TfOwner::Other ? "another node" : "undecided");
}

}  // namespace laser_moving_obstacles
