#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "laser_moving_obstacles/DetectorConfig.h"
#include "laser_moving_obstacles/ros/scan_pipeline.h"
#include "laser_moving_obstacles/ros/warning_throttle.h"

namespace laser_moving_obstacles {

/// The ROS side of the detector, shared by the nodelet and the node: subscribes to `scan`, runs
/// the ScanPipeline on each message without copying it, and publishes `moving_obstacles`,
/// `laser_odom`, TF odom_frame -> base_frame, `scan_static`, `moving_points`, `static_points`,
/// `moving_people`, `markers` and `/diagnostics`, all as
/// shared pointers and stamped with the scan's stamp. Every callback catches what it calls:
/// nothing escapes into the nodelet manager.
class Detector {
 public:
  /// `nh` resolves the topics, `private_nh` the parameters; `name` prefixes log messages.
  Detector(ros::NodeHandle nh, ros::NodeHandle private_nh, std::string name);

 private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& scan);
  /// Counts the scans missing between this one and the previous (gaps in header.seq).
  void countDropped(const sensor_msgs::LaserScan& scan);
  void processScan(const sensor_msgs::LaserScan& scan);
  void logNotes(const sensor_msgs::LaserScan& scan);
  /// Decides, over the first `tf_ownership_wait` seconds of scans, whether another node owns
  /// odom_frame -> base_frame (then it is the wheel odometry prior and we do not publish it), and
  /// hands it over to another publisher that appears at any time later.
  void decideTfOwnership(const ros::Time& stamp);
  /// Watches /tf, while this node may publish odom_frame -> base_frame, for another publisher of it.
  void tfWatchCallback(const ros::MessageEvent<const tf2_msgs::TFMessage>& event);
  /// Waits, at most `tf_wait` of steady time, for the wheel odometry at the scan's stamp when TF
  /// has not reached that stamp yet; after a wait that ran out, not again until TF gets there.
  void waitForWheelOdometry(const ros::Time& stamp);
  void publish(const sensor_msgs::LaserScan& scan);
  /// The status, worst first: no scans (WARN before the first, ERROR when they stopped), no
  /// mounting, laser odometry falling back in more than a tenth of the scans, processing slower
  /// than the scans, scans lost before the detector.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  /// Scans per second of steady time that reached the callback, over the last 100 and up to now.
  double arrivalRate() const;
  /// Publishes the diagnostics on a steady clock, scans or not (a missing or stopped scanner is seen).
  void diagnosticsTimerCallback(const ros::SteadyTimerEvent& event);
  /// dynamic_reconfigure: applies the thresholds of config/Detector.cfg between two scans.
  void reconfigure(DetectorConfig& config, std::uint32_t level);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  std::string name_;

  std::mutex pipeline_mutex_;  // scans and reconfiguration may come from different threads
  std::unique_ptr<ScanPipeline> pipeline_;
  std::unique_ptr<dynamic_reconfigure::Server<DetectorConfig>> reconfigure_server_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  diagnostic_updater::Updater diagnostics_;

  ros::Publisher obstacles_publisher_, odometry_publisher_, static_scan_publisher_, markers_publisher_;
  ros::Publisher moving_points_publisher_, static_points_publisher_, moving_people_publisher_;
  ros::Subscriber scan_subscriber_, tf_watch_subscriber_;
  ros::SteadyTimer diagnostics_timer_;

  // Settings
  // Node settings (loadNodeSettings()).
  bool publish_tf_ = false;
  double tf_ownership_wait_ = 0.0;  // s
  double tf_wait_ = 0.0;            // s
  double marker_lifetime_ = 0.0;    // s
  std::int32_t obstacle_marker_ids_ = 0;  // in use by the last markers published

  // Repeated warnings: per reason, per frame, once
  WarningThrottle skip_warnings_{5.0}, mounting_warnings_{10.0}, prior_warnings_{10.0};
  WarningThrottle angle_warnings_ = WarningThrottle::once();
  WarningThrottle transform_warnings_{5.0}, refused_prior_warnings_{5.0}, dropped_warnings_{10.0};

  // TF ownership
  enum class TfOwner { Undecided, Us, Other } tf_owner_ = TfOwner::Undecided;
  ros::Time first_stamp_;
  /// The stamp of the scan whose wait for the wheel odometry ran out.
  std::optional<ros::Time> wheel_odometry_away_since_;
  /// What the TF watch saw (its callback may run on another thread than the scans'): the stamps
  /// this node published odom_frame -> base_frame at lately, and another publisher of it.
  std::mutex tf_watch_mutex_;
  std::deque<ros::Time> sent_tf_stamps_;
  std::string other_tf_publisher_;
  std::string tf_handed_over_to_;  // for the diagnostics: who took TF over, and when

  /// When the last scan arrived (steady clock), for the diagnostics' "no scan for" warning.
  ros::SteadyTime last_scan_arrival_;

  // Statistics for diagnostics
  std::deque<double> processing_ms_;  // last 100 scans
  std::deque<double> scan_stamps_;    // last 100 scans
  std::deque<double> scan_arrivals_;  // steady time (s) of the last 100 scans received
  std::deque<bool> recent_fallbacks_; // last 100 scans: the laser odometry fell back
  bool mounting_missing_ = false;     // the last scan's frame has no TF from base_frame
  std::size_t dropped_at_last_diagnostics_ = 0;
  std::size_t scans_ = 0, skipped_ = 0, fallbacks_ = 0, overruled_priors_ = 0;
  WheelDriftEstimate wheel_drift_;
  /// Transforms refused as corrupt, wheel priors refused as implausible, and scans lost before
  /// they reached the callback (gaps in header.seq: a full subscriber queue or network).
  std::size_t bad_transforms_ = 0, refused_priors_ = 0, dropped_ = 0;
  std::optional<std::uint32_t> last_seq_;
  std::string last_odometry_status_ = "no scan yet";
  double last_goodness_ = 0.0;
};

}  // namespace laser_moving_obstacles
