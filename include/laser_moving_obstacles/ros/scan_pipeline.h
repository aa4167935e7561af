#pragma once

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "laser_moving_obstacles/MovingObstacleArray.h"
#include "laser_moving_obstacles/core/detector_params.h"
#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/scan_perception.h"
#include "laser_moving_obstacles/ros/detection_messages.h"
#include "laser_moving_obstacles/ros/scan_conversion.h"

namespace laser_moving_obstacles {

/// Frames and TF use of the pipeline.
struct PipelineSettings {
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  /// Take the sensor's motion between scans from TF odom_frame -> base_frame (wheel odometry)
  /// as the prior of the laser odometry, when TF has it at the scan's stamp.
  bool use_wheel_odometry = true;
};

/// What happened on one scan that a user should hear about; the caller logs it.
struct PipelineNotes {
  std::string skipped;          ///< why the scan was not processed, or empty
  bool no_mounting = false;     ///< no TF base_frame -> scan frame: sensor assumed at base_frame
  bool no_wheel_prior = false;  ///< wheel odometry wanted but not in TF at this stamp
  bool time_went_backwards = false;
  bool frame_changed = false;   ///< odometry and tracks restarted from base_frame's current pose
  bool mounting_found = false;  ///< TF base_frame -> scan frame appeared: restarted the same way
  bool size_changed = false;
  bool angles_disagree = false;  ///< ranges.size() differs from what the angle fields announce
  /// A transform TF holds but that cannot be used (non-finite, astronomically far, not a rotation),
  /// with the frames: treated as missing.
  std::string bad_transform;
  /// The wheel odometry's motion since the previous scan is faster than the robot can move: the
  /// laser odometry ignored it (OdometryEstimate::prior_refused).
  bool wheel_prior_refused = false;
  /// The mask of the robot's own body changed on this scan: what is masked, in words
  /// (BodyMask::describe); body_mask_first on the first one.
  std::string body_masked;
  bool body_mask_first = false;
};

/// One scan through the whole detector: the perception (segments, polylines, significant points),
/// then laser odometry, matching, displacement and tracking, with the sensor mounting and the
/// wheel odometry prior read from a TF buffer. The nodelet and process_bag share it, so both
/// compute exactly the same thing. Messages are built as shared pointers for publishing.
class ScanPipeline {
 public:
  ScanPipeline(const DetectorParams& params, const PipelineSettings& settings);

  void setParams(const DetectorParams& params);
  const DetectorParams& params() const { return params_; }
  const PipelineSettings& settings() const { return settings_; }

  /// Processes a scan. `tf` may be empty; `wheel_odometry_allowed` is false where odom_frame ->
  /// base_frame in `tf` is the detector's own output. Returns false when the scan was skipped
  /// (notes().skipped says why).
  bool process(const sensor_msgs::LaserScan& scan, const tf2::BufferCore& tf, bool wheel_odometry_allowed);

  const PipelineNotes& notes() const { return notes_; }
  const ScanFeatures& features() const { return perception_.features(); }
  const DetectionResult& result() const { return detector_.result(); }
  const DetectorFrames& frames() const { return frames_; }
  /// s since the previous processed scan (0 on the first).
  double interval() const { return interval_; }
  /// Whether the fixed frame's origin was taken from wheel odometry (else: base_frame at the first scan).
  bool anchoredToWheelOdometry() const { return anchored_to_wheel_odometry_; }

  /// How the last scan's beams were read (upside-down scanner, negative angle_increment).
  const ScanOrientation& orientation() const { return orientation_; }
  /// Beams of the last scan on MOVING objects, as indices into its ranges, ascending.
  const std::vector<std::uint32_t>& movingBeams() const { return moving_beams_; }
  /// Beams of the last scan that saw a surface, not on MOVING objects and not the robot's body
  /// (nor nearer than min_range), as indices into its ranges, ascending. Computed on each call.
  std::vector<std::uint32_t> staticBeams() const;

  MovingObstacleArrayPtr makeObstacles(const ros::Time& stamp) const;
  nav_msgs::OdometryPtr makeOdometry(const ros::Time& stamp) const;

  /// Forgets everything: the next scan starts over (odometry at base_frame's origin).
  void reset();

 private:
  /// Forgets odometry and tracks, but the next scan starts where base_frame is now.
  void restartFromCurrentBasePose();
  /// Notes (and acts on) a scan of another frame or size, or one that went back in time.
  void noticeChanges(const sensor_msgs::LaserScan& scan, const std::string& frame);
  /// Looks the sensor's mounting on base_frame up while it is not known, or the frame changed.
  void updateMounting(const tf2::BufferCore& tf, const std::string& frame);
  /// The sensor's pose in odom_frame by the wheels at `stamp`, when wanted, allowed and in TF.
  std::optional<Pose2> wheelSensorPose(const tf2::BufferCore& tf, const ros::Time& stamp,
                                       bool wheel_odometry_allowed);
  /// Places the core's origin in the fixed frame, on the first scan of a start or restart.
  void placeOrigin(const std::optional<Pose2>& wheel_sensor_pose);
  /// The moving beams in the message's order, and what the next scan compares with.
  void finishScan(const sensor_msgs::LaserScan& scan, const DetectionResult& result,
                  const std::optional<Pose2>& wheel_sensor_pose);
  /// Learns the robot's body from this scan while it is not known, and masks it once it is.
  void learnBody(const ScanView& scan);
  void forgetBody();
  /// The transform, or nothing when TF lacks it or holds a corrupt one (noted in bad_transform).
  std::optional<geometry_msgs::Transform> lookup(const tf2::BufferCore& tf, const std::string& target,
                                                const std::string& source, const ros::Time& stamp);

  DetectorParams params_;
  PipelineSettings settings_;
  ScanPerception perception_;
  MotionDetector detector_;
  BodyMask body_mask_;
  DetectorFrames frames_;
  PipelineNotes notes_;
  ScanOrientation orientation_;
  std::vector<float> reversed_ranges_;      ///< the scan's ranges when read last to first
  std::vector<std::uint32_t> moving_beams_;

  bool started_ = false;
  /// After a frame change or a late mounting: the next start keeps base_frame where it is instead
  /// of re-anchoring to the wheel odometry, so laser_odom stays continuous.
  bool restarting_ = false;
  bool anchored_to_wheel_odometry_ = false;
  bool mounting_known_ = false;  ///< base_from_sensor comes from TF (else: sensor at base_frame)
  Pose2 start_base_pose_;        ///< base_frame in the fixed frame when the odometry (re)starts
  /// Wheel odometry of the sensor at the last scan where TF had it, and the laser odometry's pose
  /// (core origin frame) at that scan: after an outage, the wheels' increment since then is
  /// applied from there, so their travel during the outage is not counted twice.
  std::optional<Pose2> previous_wheel_sensor_pose_;
  Pose2 wheel_anchor_pose_;
  ros::Time previous_stamp_;
  std::size_t previous_size_ = 0;
  double interval_ = 0.0;
};

}  // namespace laser_moving_obstacles
