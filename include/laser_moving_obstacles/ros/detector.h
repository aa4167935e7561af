#pragma once

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <string>

#include "laser_moving_obstacles/core/scan_perception.h"

namespace laser_moving_obstacles {

/// The ROS side of the detector, shared by the nodelet and the node: subscribes to `scan`, runs
/// the ROS-free pipeline on each message without copying it, and publishes the results as shared
/// pointers. Every callback catches what it calls: nothing escapes into the nodelet manager.
class Detector {
 public:
  /// `nh` resolves the topics, `private_nh` the parameters; `name` prefixes log messages.
  Detector(ros::NodeHandle nh, ros::NodeHandle private_nh, std::string name);

 private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& scan);
  void processScan(const sensor_msgs::LaserScan& scan);
  /// Warns (once per change) about input that can be processed but looks wrong.
  void checkStream(const sensor_msgs::LaserScan& scan);

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  std::string name_;
  ros::Publisher markers_publisher_;
  ros::Subscriber scan_subscriber_;

  ScanPerception perception_;
  double marker_lifetime_ = 0.5;  // s

  std::size_t last_beam_count_ = 0;
  std::string last_frame_id_;
  ros::Time last_stamp_;
  bool warned_announced_count_ = false;
};

}  // namespace laser_moving_obstacles
