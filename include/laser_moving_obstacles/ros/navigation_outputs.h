#pragma once

#include <geometry_msgs/PoseArray.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/MovingObstacleArray.h"

namespace laser_moving_obstacles {

/// The points of `beams` (indices into scan.ranges, ascending) in the scan's frame, as a dense
/// PointCloud2 of float32 x, y, z (z = 0), one point per beam in that order; stamped like the scan.
/// What a costmap's obstacle layer reads.
sensor_msgs::PointCloud2Ptr makeBeamCloud(const sensor_msgs::LaserScan& scan, const std::vector<std::uint32_t>& beams);

/// The MOVING obstacles of `obstacles` (a person is one of them) as poses: at the obstacle's
/// position, heading along its velocity (identity when it has none); the array's header.
geometry_msgs::PoseArrayPtr makeMovingPoses(const MovingObstacleArray& obstacles);

}  // namespace laser_moving_obstacles
