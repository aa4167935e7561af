#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "laser_moving_obstacles/MovingObstacleArray.h"
#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

geometry_msgs::Pose toPoseMessage(const Pose2& pose);
geometry_msgs::Transform toTransformMessage(const Pose2& pose);
/// The planar part of a transform (its yaw about z: the direction of the child frame's x axis).
Pose2 toPose2(const geometry_msgs::Transform& transform);
/// Whether the child frame's z axis points down in the parent frame (a scanner mounted upside
/// down, roll pi).
bool isUpsideDown(const geometry_msgs::Transform& transform);

/// Where the detector's estimate sits in the fixed frame. The detection core starts its odometry
/// at the origin on its first scan; `fixed_from_origin` places that origin in the odometry frame,
/// and `base_from_sensor` is the sensor's mounting on the robot.
struct DetectorFrames {
  Pose2 fixed_from_origin;
  Pose2 base_from_sensor;
  std::string fixed_frame;  ///< odom_frame
  std::string base_frame;
  std::string sensor_frame;
  /// The scanner is upside down: the core's sensor frame is sensor_frame turned upright (roll pi).
  bool sensor_upside_down = false;

  Pose2 sensorPose(const DetectionResult& result) const { return fixed_from_origin * result.odometry.pose; }
  Pose2 basePose(const DetectionResult& result) const { return sensorPose(result) * base_from_sensor.inverse(); }
};

/// Every tracked object of the scan in the fixed frame, with the sensor's pose, then the people
/// (DetectionResult::people: one obstacle each, with the significant points and outlines of its
/// parts and the parts themselves), then the MOVING objects hidden in this scan
/// (DetectionResult::hidden_objects), without significant points or outline. An object or hidden
/// object that is a person's part is only reported as that part.
MovingObstacleArrayPtr makeObstacleArray(const ScanFeatures& features, const DetectionResult& result,
                                         const DetectorFrames& frames, const ros::Time& stamp);

/// The laser odometry of base_frame in the fixed frame, with its covariance (x, y, yaw; the
/// unobserved z, roll and pitch get a large variance) and the velocity in base_frame; `interval`
/// is the time since the previous scan (s), which scales the velocity's covariance.
nav_msgs::OdometryPtr makeLaserOdometry(const DetectionResult& result, const DetectorFrames& frames,
                                        const ros::Time& stamp, double interval);

/// The scan with the beams on moving objects set to NaN (REP-117: no valid measurement), so that
/// mapping and costmaps neither mark nor clear through them.
sensor_msgs::LaserScanPtr makeStaticScan(const sensor_msgs::LaserScan& scan,
                                         const std::vector<std::uint32_t>& moving_beams);

/// Markers of the tracked objects: outlines (a person's leg by leg) coloured by state (grey
/// unknown, blue static, red moving), velocity arrows and ids of moving objects. They are in
/// `sensor_frame`, the scan's, with the fixed frame's pose in it (from obstacles.sensor_pose) as
/// each marker's pose: RViz shows them with the scan whether or not TF connects the fixed frame to
/// the scanner (a recording without TF). `ids_in_use`: how many marker ids the previous call used,
/// updated; those this call no longer uses are deleted one by one. Not DELETEALL: RViz 1.14
/// applies it to every namespace, and would remove the scan's markers published before it.
void appendObstacleMarkers(const MovingObstacleArray& obstacles, const std::string& sensor_frame,
                           double lifetime_seconds, visualization_msgs::MarkerArray& markers,
                           std::int32_t& ids_in_use);

}  // namespace laser_moving_obstacles
