#include "laser_moving_obstacles/ros/detector.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <boost/any.hpp>
#include <exception>
#include <thread>
#include <type_traits>
#include <vector>

#include "laser_moving_obstacles/ros/detector_parameters.h"
#include "laser_moving_obstacles/ros/navigation_outputs.h"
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
/// The laser odometry is reported as failing when it fell back in more than this share of the
/// last 100 scans (an occasional fallback, a featureless moment, is no failure).
constexpr double kMaxFallbackShare = 0.1;
/// Scans whose processing times are needed before the detector can say it falls behind.
constexpr std::size_t kMinScansForTiming = 10;
/// Scans kept for the statistics of the diagnostics.
constexpr std::size_t kScansKeptForDiagnostics = 100;
/// Stamps of its own odom_frame -> base_frame the detector remembers, to tell them on /tf from
/// another publisher's (two nodelets of one manager share the caller id).
constexpr std::size_t kSentTfStampsKept = 200;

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
  const NodeSettings node = loadNodeSettings(private_nh_, name_);
  PipelineSettings settings;
  settings.odom_frame = withoutLeadingSlash(node.odom_frame);
  settings.base_frame = withoutLeadingSlash(node.base_frame);
  settings.use_wheel_odometry = node.use_wheel_odometry;
  publish_tf_ = node.publish_tf;
  tf_ownership_wait_ = node.tf_ownership_wait;
  tf_wait_ = node.tf_wait;
  marker_lifetime_ = node.marker_lifetime;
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
  moving_points_publisher_ = nh_.advertise<sensor_msgs::PointCloud2>("moving_points", 10);
  static_points_publisher_ = nh_.advertise<sensor_msgs::PointCloud2>("static_points", 10);
  moving_people_publisher_ = nh_.advertise<geometry_msgs::PoseArray>("moving_people", 10);
  scan_subscriber_ = nh_.subscribe("scan", 5, &Detector::scanCallback, this);
  if (publish_tf_) tf_watch_subscriber_ = nh_.subscribe("/tf", 100, &Detector::tfWatchCallback, this);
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
  scan_arrivals_.push_back(last_scan_arrival_.toSec());
  if (scan_arrivals_.size() > kScansKeptForDiagnostics) scan_arrivals_.pop_front();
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

void Detector::tfWatchCallback(const ros::MessageEvent<const tf2_msgs::TFMessage>& event) {
  try {
    const PipelineSettings& settings = pipeline_->settings();  // the frames never change
    const bool from_this_node = event.getPublisherName() == ros::this_node::getName();
    std::lock_guard<std::mutex> lock(tf_watch_mutex_);
    if (!other_tf_publisher_.empty()) return;
    for (const geometry_msgs::TransformStamped& transform : event.getConstMessage()->transforms) {
      if (withoutLeadingSlash(transform.header.frame_id) != settings.odom_frame ||
          withoutLeadingSlash(transform.child_frame_id) != settings.base_frame) {
        continue;
      }
      const bool sent_here = from_this_node && std::find(sent_tf_stamps_.begin(), sent_tf_stamps_.end(),
                                                         transform.header.stamp) != sent_tf_stamps_.end();
      if (!sent_here) other_tf_publisher_ = event.getPublisherName();
    }
  } catch (const std::exception& error) {
    ROS_ERROR_THROTTLE(5.0, "[%s] TF watch: %s", name_.c_str(), error.what());
  }
}

void Detector::decideTfOwnership(const ros::Time& stamp) {
  const PipelineSettings& settings = pipeline_->settings();
  if (tf_owner_ == TfOwner::Us) {
    std::lock_guard<std::mutex> lock(tf_watch_mutex_);
    if (other_tf_publisher_.empty()) return;
    // Two publishers of one transform make it jump between them: hand it over, and start over on
    // the other's odometry so the outputs stay in the frame the rest of the robot uses.
    tf_owner_ = TfOwner::Other;
    tf_handed_over_to_ = other_tf_publisher_;
    ROS_WARN("[%s] %s -> %s is now also published by %s: no longer publishing it, using it as the "
             "odometry prior; odometry and tracks start over", name_.c_str(), settings.odom_frame.c_str(),
             settings.base_frame.c_str(), other_tf_publisher_.c_str());
    pipeline_->reset();
    return;
  }
  if (tf_owner_ != TfOwner::Undecided) return;
  if (first_stamp_.isZero() || stamp < first_stamp_) first_stamp_ = stamp;  // also after a time jump back
  if (tf_buffer_.canTransform(settings.odom_frame, settings.base_frame, ros::Time(0))) {
    tf_owner_ = TfOwner::Other;
    ROS_INFO("[%s] %s -> %s is published by another node: using it as the odometry prior and not "
             "publishing it", name_.c_str(), settings.odom_frame.c_str(), settings.base_frame.c_str());
    return;
  }
  if ((stamp - first_stamp_).toSec() >= tf_ownership_wait_) {
    tf_owner_ = TfOwner::Us;
    ROS_INFO("[%s] no %s -> %s from another node: publishing the laser odometry on TF", name_.c_str(),
             settings.odom_frame.c_str(), settings.base_frame.c_str());
  }
}

void Detector::waitForWheelOdometry(const ros::Time& stamp) {
  const PipelineSettings& settings = pipeline_->settings();
  if (!settings.use_wheel_odometry || tf_owner_ == TfOwner::Us || !(tf_wait_ > 0.0)) return;
  const std::string& odom = settings.odom_frame;
  const std::string& base = settings.base_frame;
  if (tf_buffer_.canTransform(odom, base, stamp)) return;
  // Asked first, so that a robot without wheel odometry costs no exception per scan.
  std::optional<ros::Time> latest;
  if (tf_buffer_.canTransform(odom, base, ros::Time(0))) {
    try {
      latest = tf_buffer_.lookupTransform(odom, base, ros::Time(0)).header.stamp;
    } catch (const std::exception&) {
      return;  // gone between the two calls (a time jump cleared the buffer): no wait
    }
  }
  if (latest && *latest >= stamp) return;  // a gap in TF, or older than its history: waiting brings nothing
  // Since a wait ran out, the wheel odometry is away until TF has reached that stamp again.
  if (wheel_odometry_away_since_ && (!latest || *latest < *wheel_odometry_away_since_)) return;
  wheel_odometry_away_since_.reset();
  // Steady time: a paused /clock must not hold the scan for ever.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(tf_wait_);
  while (std::chrono::steady_clock::now() < deadline && ros::ok()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (tf_buffer_.canTransform(odom, base, stamp)) return;
  }
  wheel_odometry_away_since_ = stamp;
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
  waitForWheelOdometry(scan.header.stamp);
  const bool processed = pipeline_->process(scan, tf_buffer_, tf_owner_ != TfOwner::Us);
  bad_transforms_ += !pipeline_->notes().bad_transform.empty();
  mounting_missing_ = pipeline_->notes().no_mounting;
  refused_priors_ += pipeline_->notes().wheel_prior_refused;
  if (pipeline_->notes().time_went_backwards) {
    tf_buffer_.clear();  // its history belongs to the other timeline
    wheel_odometry_away_since_.reset();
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
  recent_fallbacks_.push_back(isFallback(odometry.status));
  for (auto* window : {&processing_ms_, &scan_stamps_}) {
    if (window->size() > kScansKeptForDiagnostics) window->pop_front();
  }
  if (recent_fallbacks_.size() > kScansKeptForDiagnostics) recent_fallbacks_.pop_front();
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
    {
      std::lock_guard<std::mutex> lock(tf_watch_mutex_);
      sent_tf_stamps_.push_back(stamp);
      if (sent_tf_stamps_.size() > kSentTfStampsKept) sent_tf_stamps_.pop_front();
    }
    tf_broadcaster_.sendTransform(transform);
  }
  if (static_scan_publisher_.getNumSubscribers() > 0) {
    static_scan_publisher_.publish(makeStaticScan(scan, pipeline_->movingBeams()));
  }
  if (moving_points_publisher_.getNumSubscribers() > 0) {
    moving_points_publisher_.publish(makeBeamCloud(scan, pipeline_->movingBeams()));
  }
  if (static_points_publisher_.getNumSubscribers() > 0) {
    static_points_publisher_.publish(makeBeamCloud(scan, pipeline_->staticBeams()));
  }
  if (moving_people_publisher_.getNumSubscribers() > 0) moving_people_publisher_.publish(makeMovingPoses(*obstacles));
  if (markers_publisher_.getNumSubscribers() > 0) {
    std_msgs::Header header = scan.header;
    header.frame_id = pipeline_->frames().sensor_frame;
    visualization_msgs::MarkerArrayPtr markers = makeScanMarkers(pipeline_->features(), header, marker_lifetime_,
                                                                   pipeline_->frames().sensor_upside_down);
    appendObstacleMarkers(*obstacles, header.frame_id, marker_lifetime_, *markers, obstacle_marker_ids_);
    markers_publisher_.publish(markers);
  }
}

double Detector::arrivalRate() const {
  if (scan_arrivals_.size() < 2) return 0.0;
  // Over the window up to now: scans that stopped arriving bring the rate down.
  const double span = ros::SteadyTime::now().toSec() - scan_arrivals_.front();
  return span > 0.0 ? (scan_arrivals_.size() - 1) / span : 0.0;
}

void Detector::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const std::vector<double> times(processing_ms_.begin(), processing_ms_.end());
  const double rate = scan_stamps_.size() >= 2 && scan_stamps_.back() > scan_stamps_.front()
                          ? (scan_stamps_.size() - 1) / (scan_stamps_.back() - scan_stamps_.front())
                          : 0.0;
  const double since_last_scan = (ros::SteadyTime::now() - last_scan_arrival_).toSec();
  const double median_ms = median(times);
  const std::size_t recent_fallbacks = std::count(recent_fallbacks_.begin(), recent_fallbacks_.end(), true);
  const std::size_t dropped_lately = dropped_ - dropped_at_last_diagnostics_;
  dropped_at_last_diagnostics_ = dropped_;
  const PipelineSettings& settings = pipeline_->settings();
  char text[160];

  status.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
  if (scans_ == 0) {
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "no scan processed yet");
  } else if (since_last_scan > std::max(kMinStaleScanSeconds, kStaleScanIntervals / std::max(rate, 1e-3))) {
    std::snprintf(text, sizeof(text), "no scan for %.1f s", since_last_scan);
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::ERROR, text);
  }
  if (mounting_missing_) {
    std::snprintf(text, sizeof(text), "no TF %s -> %s: scanner assumed at %s", settings.base_frame.c_str(),
                  pipeline_->frames().sensor_frame.c_str(), settings.base_frame.c_str());
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, text);
  }
  if (recent_fallbacks > kMaxFallbackShare * recent_fallbacks_.size()) {
    std::snprintf(text, sizeof(text), "laser odometry fell back in %zu of the last %zu scans (%s)", recent_fallbacks,
                  recent_fallbacks_.size(), last_odometry_status_.c_str());
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, text);
  }
  if (rate > 0.0 && times.size() >= kMinScansForTiming && median_ms > 1000.0 / rate) {
    std::snprintf(text, sizeof(text), "falling behind: %.1f ms per scan, scans %.1f ms apart", median_ms,
                  1000.0 / rate);
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, text);
  }
  if (dropped_lately > 0) {
    std::snprintf(text, sizeof(text), "%zu scans lost before the detector since the last update", dropped_lately);
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, text);
  }
  status.add("scan rate (Hz)", rate);
  status.add("scan arrival rate (Hz)", arrivalRate());
  status.add("processing time, median of the last 100 scans (ms)", median_ms);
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
  if (!tf_handed_over_to_.empty()) status.add("TF handed over to", tf_handed_over_to_);
}

}  // namespace laser_moving_obstacles
