#pragma once

#include <ros/node_handle.h>

#include <string>

#include "laser_moving_obstacles/core/detector_params.h"

namespace laser_moving_obstacles {

/// Reads the pipeline's parameters from a (private) node handle; a parameter that is not set keeps
/// its default. Names and units: README and config/default.yaml.
DetectorParams loadDetectorParams(const ros::NodeHandle& private_nh);

/// The settings the node reads itself (kNodeSettingSpecs). Their defaults are the table's, which
/// loadNodeSettings gives each one not set; a number outside its range is logged, naming it, and
/// its default used. (The members hold no defaults of their own.)
struct NodeSettings {
  std::string odom_frame;
  std::string base_frame;
  bool use_wheel_odometry{};
  bool publish_tf{};
  double tf_ownership_wait{};  ///< s
  double tf_wait{};            ///< s
  double marker_lifetime{};    ///< s
};
NodeSettings loadNodeSettings(const ros::NodeHandle& private_nh, const std::string& node_name);

}  // namespace laser_moving_obstacles
