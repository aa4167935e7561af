#pragma once

#include <ros/node_handle.h>

#include "laser_moving_obstacles/core/scan_perception.h"

namespace laser_moving_obstacles {

/// Reads the perception parameters from a (private) node handle; a parameter that is not set keeps
/// its default. Names and units are listed in the README and config/default.yaml.
PerceptionParams loadPerceptionParams(const ros::NodeHandle& private_nh);

}  // namespace laser_moving_obstacles
