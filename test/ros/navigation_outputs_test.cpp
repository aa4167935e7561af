// The outputs a navigation stack reads without custom code: clouds of beams, poses of movers.
#include <gtest/gtest.h>

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <limits>
#include <vector>

#include "laser_moving_obstacles/ros/navigation_outputs.h"

using namespace laser_moving_obstacles;

namespace {

sensor_msgs::LaserScan fanOfRanges(const std::vector<float>& ranges) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = ros::Time(12.5);
  scan.header.frame_id = "/laser";
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.5f;
  scan.angle_max = scan.angle_min + scan.angle_increment * (ranges.size() - 1);
  scan.range_min = 0.1f;
  scan.range_max = 30.f;
  scan.ranges = ranges;
  return scan;
}

MovingObstacle obstacleAt(double x, double y, double vx, double vy, std::uint8_t state) {
  MovingObstacle obstacle;
  obstacle.position.x = x;
  obstacle.position.y = y;
  obstacle.velocity.x = vx;
  obstacle.velocity.y = vy;
  obstacle.state = state;
  return obstacle;
}

}  // namespace

TEST(NavigationOutputs, ACloudHoldsTheListedBeamsInTheScansFrameAndStamp) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const sensor_msgs::LaserScan scan = fanOfRanges({1.f, nan, 2.f, 3.f, 4.f});
  const sensor_msgs::PointCloud2Ptr cloud = makeBeamCloud(scan, {0, 2, 4});
  EXPECT_EQ(cloud->header.stamp, scan.header.stamp);
  EXPECT_EQ(cloud->header.frame_id, "laser");
  ASSERT_EQ(cloud->width * cloud->height, 3u);
  EXPECT_TRUE(cloud->is_dense);
  sensor_msgs::PointCloud2ConstIterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z");
  const std::vector<std::uint32_t> beams = {0, 2, 4};
  for (std::uint32_t beam : beams) {
    const double angle = -1.0 + 0.5 * beam;
    EXPECT_NEAR(*x, scan.ranges[beam] * std::cos(angle), 1e-5) << beam;
    EXPECT_NEAR(*y, scan.ranges[beam] * std::sin(angle), 1e-5) << beam;
    EXPECT_EQ(*z, 0.f);
    ++x, ++y, ++z;
  }
}

TEST(NavigationOutputs, NoBeamsIsAnEmptyCloudWithItsFields) {
  const sensor_msgs::PointCloud2Ptr cloud = makeBeamCloud(fanOfRanges({1.f, 2.f}), {});
  EXPECT_EQ(cloud->width, 0u);
  EXPECT_EQ(cloud->fields.size(), 3u);
  EXPECT_TRUE(cloud->data.empty());
}

TEST(NavigationOutputs, OnlyMovingObstaclesArePosesHeadingAlongTheirVelocity) {
  MovingObstacleArray obstacles;
  obstacles.header.frame_id = "odom";
  obstacles.header.stamp = ros::Time(3.0);
  obstacles.obstacles = {obstacleAt(1.0, 2.0, 0.0, 1.0, MovingObstacle::MOVING),
                         obstacleAt(5.0, 5.0, 0.0, 0.0, MovingObstacle::STATIC),
                         obstacleAt(-1.0, 0.5, 0.0, 0.0, MovingObstacle::MOVING),
                         obstacleAt(2.0, 0.0, 1.0, 1.0, MovingObstacle::UNKNOWN)};
  const geometry_msgs::PoseArrayPtr poses = makeMovingPoses(obstacles);
  EXPECT_EQ(poses->header.frame_id, "odom");
  EXPECT_EQ(poses->header.stamp, obstacles.header.stamp);
  ASSERT_EQ(poses->poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses->poses[0].position.x, 1.0);
  EXPECT_DOUBLE_EQ(poses->poses[0].position.y, 2.0);
  EXPECT_NEAR(2.0 * std::atan2(poses->poses[0].orientation.z, poses->poses[0].orientation.w), M_PI / 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(poses->poses[1].position.x, -1.0);
  EXPECT_DOUBLE_EQ(poses->poses[1].orientation.w, 1.0);  // no velocity: no heading
}
