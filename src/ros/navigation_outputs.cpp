#include "laser_moving_obstacles/ros/navigation_outputs.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

#include "laser_moving_obstacles/ros/scan_conversion.h"

namespace laser_moving_obstacles {

sensor_msgs::PointCloud2Ptr makeBeamCloud(const sensor_msgs::LaserScan& scan, const std::vector<std::uint32_t>& beams) {
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  cloud->header = scan.header;
  cloud->header.frame_id = withoutLeadingSlash(scan.header.frame_id);
  sensor_msgs::PointCloud2Modifier modifier(*cloud);
  modifier.setPointCloud2FieldsByString(1, "xyz");
  modifier.resize(beams.size());
  cloud->height = 1;
  cloud->is_dense = true;
  if (beams.empty()) return cloud;  // an iterator over no data would read data.front()
  sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z");
  for (std::uint32_t beam : beams) {
    const double angle = scan.angle_min + static_cast<double>(beam) * scan.angle_increment;
    const double range = scan.ranges[beam];
    *x = static_cast<float>(range * std::cos(angle));
    *y = static_cast<float>(range * std::sin(angle));
    *z = 0.f;
    ++x, ++y, ++z;
  }
  return cloud;
}

geometry_msgs::PoseArrayPtr makeMovingPoses(const MovingObstacleArray& obstacles) {
  geometry_msgs::PoseArrayPtr poses(new geometry_msgs::PoseArray);
  poses->header = obstacles.header;
  for (const MovingObstacle& obstacle : obstacles.obstacles) {
    if (obstacle.state != MovingObstacle::MOVING) continue;
    geometry_msgs::Pose pose;
    pose.position = obstacle.position;
    const double speed = std::hypot(obstacle.velocity.x, obstacle.velocity.y);
    const double heading = speed > 0.0 ? std::atan2(obstacle.velocity.y, obstacle.velocity.x) : 0.0;
    pose.orientation.z = std::sin(heading / 2.0);
    pose.orientation.w = std::cos(heading / 2.0);
    poses->poses.push_back(pose);
  }
  return poses;
}

}  // namespace laser_moving_obstacles
