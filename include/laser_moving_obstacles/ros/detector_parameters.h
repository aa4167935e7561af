#pragma once

#include <ros/node_handle.h>

#include "laser_moving_obstacles/core/detector_params.h"

namespace laser_moving_obstacles {

/// Reads the pipeline's parameters from a (private) node handle; a parameter that is not set keeps
/// its default. Names and units: README and config/default.yaml.
DetectorParams loadDetectorParams(const ros::NodeHandle& private_nh);

}  // namespace laser_moving_obstacles
