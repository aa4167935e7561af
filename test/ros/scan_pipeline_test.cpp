// ScanPipeline without a ROS master: LaserScan and TF in, detection out. A scan whose beams turn
// clockwise (negative angle_increment) and a scanner mounted upside down see the same world as
// the upright scanner, and must give the same obstacles, odometry and cleaned-scan beams.

#include <gtest/gtest.h>

#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>

#include <algorithm>
#include <set>
#include <vector>

#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/scan_pipeline.h"
#include "synthetic_room.h"

namespace laser_moving_obstacles {
namespace {

constexpr double kRate = 40.0;  // Hz
constexpr int kScans = 120;     // 3 s of the office with two people walking

enum class Mounting { Upright, ClockwiseBeams, UpsideDown };

/// The scan the scanner mounted as `mounting` takes of the office at time t: the same beams, in
/// its own frame and order.
sensor_msgs::LaserScanPtr officeLaserScan(int k, Mounting mounting) {
  const testing_support::SyntheticScanner scanner;
  std::vector<float> ranges = testing_support::officeScan(k / kRate, 0.01, static_cast<unsigned>(k + 1));
  sensor_msgs::LaserScanPtr scan(new sensor_msgs::LaserScan);
  scan->header.stamp = ros::Time(100.0 + k / kRate);
  scan->header.frame_id = "laser";
  scan->angle_min = scanner.geometry.angle_min;
  scan->angle_increment = scanner.geometry.angle_increment;
  scan->range_min = scanner.geometry.range_min;
  scan->range_max = scanner.geometry.range_max;
  const float last = static_cast<float>(ranges.size() - 1);
  if (mounting == Mounting::ClockwiseBeams) {
    // The same beams listed from the last to the first.
    scan->angle_min = scanner.geometry.angle_min + last * scanner.geometry.angle_increment;
    scan->angle_increment = -scanner.geometry.angle_increment;
    std::reverse(ranges.begin(), ranges.end());
  }
  if (mounting == Mounting::UpsideDown) {
    // Upside down, the direction at angle a of the upright scanner is at -a in the scanner's
    // frame: with the field of view symmetric, beam k sees what the upright beam n - 1 - k sees.
    std::reverse(ranges.begin(), ranges.end());
  }
  scan->angle_max = scan->angle_min + last * scan->angle_increment;
  scan->ranges = ranges;
  return scan;
}

/// base_link -> laser into `tf`: 0.2 m ahead, 0.1 m to the left, turned 0.3 rad; rolled by pi
/// when upside down.
void addMounting(Mounting mounting, tf2::BufferCore& tf) {
  geometry_msgs::TransformStamped transform;
  transform.header.frame_id = "base_link";
  transform.child_frame_id = "laser";
  transform.transform.translation.x = 0.2;
  transform.transform.translation.y = 0.1;
  const double half_yaw = 0.15;
  if (mounting == Mounting::UpsideDown) {
    // q_yaw * q_roll(pi)
    transform.transform.rotation.x = std::cos(half_yaw);
    transform.transform.rotation.y = std::sin(half_yaw);
  } else {
    transform.transform.rotation.z = std::sin(half_yaw);
    transform.transform.rotation.w = std::cos(half_yaw);
  }
  tf.setTransform(transform, "test", true);
}

/// What one run gives per scan.
struct OfficeRun {
  std::vector<MovingObstacleArrayPtr> obstacles;
  std::vector<nav_msgs::OdometryPtr> odometry;
  std::vector<std::set<std::uint32_t>> moving_upright_beams;  ///< as beams of the upright scanner
};

OfficeRun runOffice(Mounting mounting) {
  tf2::BufferCore tf;
  addMounting(mounting, tf);
  PipelineSettings settings;
  settings.use_wheel_odometry = false;
  ScanPipeline pipeline(DetectorParams(), settings);
  OfficeRun run;
  for (int k = 0; k < kScans; ++k) {
    const sensor_msgs::LaserScanPtr scan = officeLaserScan(k, mounting);
    EXPECT_TRUE(pipeline.process(*scan, tf, false)) << pipeline.notes().skipped;
    run.obstacles.push_back(pipeline.makeObstacles(scan->header.stamp));
    run.odometry.push_back(pipeline.makeOdometry(scan->header.stamp));
    std::set<std::uint32_t> beams;
    for (const std::uint32_t beam : pipeline.movingBeams()) {
      EXPECT_LT(beam, scan->ranges.size());
      beams.insert(mounting == Mounting::Upright ? beam : static_cast<std::uint32_t>(scan->ranges.size() - 1 - beam));
    }
    EXPECT_TRUE(std::is_sorted(pipeline.movingBeams().begin(), pipeline.movingBeams().end()));
    run.moving_upright_beams.push_back(beams);
  }
  return run;
}

void expectSameDetection(const OfficeRun& expected, const OfficeRun& actual) {
  std::size_t moving_beams = 0;
  for (int k = 0; k < kScans; ++k) {
    const auto& want = *expected.obstacles[k];
    const auto& got = *actual.obstacles[k];
    ASSERT_EQ(got.obstacles.size(), want.obstacles.size()) << "scan " << k;
    for (std::size_t i = 0; i < want.obstacles.size(); ++i) {
      EXPECT_EQ(got.obstacles[i].state, want.obstacles[i].state) << "scan " << k << " object " << i;
      EXPECT_NEAR(got.obstacles[i].position.x, want.obstacles[i].position.x, 1e-3) << "scan " << k;
      EXPECT_NEAR(got.obstacles[i].position.y, want.obstacles[i].position.y, 1e-3) << "scan " << k;
    }
    const auto& want_pose = expected.odometry[k]->pose.pose;
    const auto& got_pose = actual.odometry[k]->pose.pose;
    EXPECT_NEAR(got_pose.position.x, want_pose.position.x, 1e-3) << "scan " << k;
    EXPECT_NEAR(got_pose.position.y, want_pose.position.y, 1e-3) << "scan " << k;
    EXPECT_NEAR(got_pose.orientation.z, want_pose.orientation.z, 1e-4) << "scan " << k;
    EXPECT_EQ(actual.moving_upright_beams[k], expected.moving_upright_beams[k]) << "scan " << k;
    moving_beams += expected.moving_upright_beams[k].size();
  }
  EXPECT_GT(moving_beams, 0u) << "nobody walked: the beams were not compared";
}

TEST(ScanPipelineOrientation, ClockwiseBeamsGiveWhatTheUprightScanGives) {
  expectSameDetection(runOffice(Mounting::Upright), runOffice(Mounting::ClockwiseBeams));
}

TEST(ScanPipelineOrientation, AnUpsideDownScannerGivesWhatTheUprightOneGives) {
  const OfficeRun upright = runOffice(Mounting::Upright);
  const OfficeRun upside_down = runOffice(Mounting::UpsideDown);
  expectSameDetection(upright, upside_down);
  // The scanner's own frame is the upright one rolled by pi; its heading is the same.
  const geometry_msgs::Quaternion& q = upside_down.obstacles.back()->sensor_pose.orientation;
  const geometry_msgs::Quaternion& r = upright.obstacles.back()->sensor_pose.orientation;
  EXPECT_LT(1.0 - 2.0 * (q.x * q.x + q.y * q.y), -0.99);  // z axis down
  EXPECT_NEAR(std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)),
              std::atan2(2.0 * (r.w * r.z + r.x * r.y), 1.0 - 2.0 * (r.y * r.y + r.z * r.z)), 1e-4);
}

/// odom -> base_link from wheels that read `scale` times the true travel since the start.
void addWheelOdometry(int k, double scale, tf2::BufferCore& tf) {
  const Pose2 start = testing_support::officeWithWalkers(0.0).sensor_pose;
  const Pose2 truth = testing_support::officeWithWalkers(k / kRate).sensor_pose;
  geometry_msgs::TransformStamped transform;
  transform.header.stamp = ros::Time(100.0 + k / kRate);
  transform.header.frame_id = "odom";
  transform.child_frame_id = "base_link";
  transform.transform.translation.x = start.x + scale * (truth.x - start.x);
  transform.transform.translation.y = start.y + scale * (truth.y - start.y);
  transform.transform.rotation.z = std::sin(0.5 * truth.yaw);
  transform.transform.rotation.w = std::cos(0.5 * truth.yaw);
  tf.setTransform(transform, "test", false);
}

/// The largest step of laser_odom between two scans over a run of the office, every `stride`-th
/// scan of 40 Hz (the robot moves 1.25 cm per 40 Hz scan), in which TF gets the wheel odometry
/// scan by scan, as a live node does, except while `wheels(k)` is false; the scan frame becomes
/// `laser2` at scan `frame_change`.
template <class WheelsSeen>
double largestOdometryStep(int stride, double wheel_scale, WheelsSeen wheels, int frame_change) {
  tf2::BufferCore tf;
  ScanPipeline pipeline{DetectorParams(), PipelineSettings()};
  double largest = 0.0;
  geometry_msgs::Point previous;
  for (int k = 0; k < 200; k += stride) {
    if (wheels(k)) addWheelOdometry(k, wheel_scale, tf);
    sensor_msgs::LaserScanPtr scan = officeLaserScan(k, Mounting::Upright);
    if (k >= frame_change) scan->header.frame_id = "laser2";
    EXPECT_TRUE(pipeline.process(*scan, tf, true)) << pipeline.notes().skipped;
    const geometry_msgs::Point position = pipeline.makeOdometry(scan->header.stamp)->pose.pose.position;
    if (k > 0) largest = std::max(largest, std::hypot(position.x - previous.x, position.y - previous.y));
    previous = position;
  }
  return largest;
}

// When the wheel odometry of a 10 Hz scanner stops for 1 s (0.5 m of travel) and comes back, its
// travel during the outage is not added again on top of what the laser odometry measured meanwhile.
TEST(ScanPipelineContinuity, TheWheelOdometryReturningAfterAnOutageMakesNoJump) {
  EXPECT_LT(largestOdometryStep(4, 1.0, [](int k) { return k < 40 || k >= 80; }, 1000), 0.1);
}

// A changed scan frame restarts the odometry from base_frame's current pose, not from where
// wheels that read 20 % long put it (0.2 m apart after 1 m).
TEST(ScanPipelineContinuity, AFrameChangeKeepsTheOdometryWhereItWas) {
  EXPECT_LT(largestOdometryStep(1, 1.2, [](int) { return true; }, 100), 0.03);
}

TEST(ScanConversion, OrientationAndUprightAngles) {
  sensor_msgs::LaserScan scan;
  scan.ranges.assign(5, 1.f);
  scan.range_min = 0.1f;
  scan.range_max = 10.f;
  scan.angle_min = -1.f;
  scan.angle_increment = 0.5f;
  ScanOrientation upright = orientationOf(scan, false);
  EXPECT_FALSE(upright.reversed);
  EXPECT_FLOAT_EQ(uprightGeometry(scan, upright).angle_min, -1.f);
  const ScanOrientation upside_down = orientationOf(scan, true);
  EXPECT_TRUE(upside_down.reversed);
  EXPECT_FLOAT_EQ(uprightGeometry(scan, upside_down).angle_min, -1.f);  // -(angle of the last beam)
  EXPECT_FLOAT_EQ(uprightGeometry(scan, upside_down).angle_increment, 0.5f);
  EXPECT_EQ(upside_down.messageBeam(0, 5), 4u);

  scan.angle_min = 1.f;
  scan.angle_increment = -0.25f;
  const ScanOrientation clockwise = orientationOf(scan, false);
  EXPECT_TRUE(clockwise.reversed);
  EXPECT_FLOAT_EQ(uprightGeometry(scan, clockwise).angle_min, 0.f);
  EXPECT_FLOAT_EQ(uprightGeometry(scan, clockwise).angle_increment, 0.25f);
  const ScanOrientation clockwise_upside_down = orientationOf(scan, true);  // counter-clockwise once upright
  EXPECT_FALSE(clockwise_upside_down.reversed);
  EXPECT_FLOAT_EQ(uprightGeometry(scan, clockwise_upside_down).angle_min, -1.f);
  EXPECT_FLOAT_EQ(uprightGeometry(scan, clockwise_upside_down).angle_increment, 0.25f);

  scan.angle_max = 0.f;
  EXPECT_EQ(describeLaserScanProblem(scan), "header.frame_id is empty");  // the angles are fine
  EXPECT_EQ(announcedBeamCount(scan), 5);
  scan.angle_increment = 0.f;
  EXPECT_NE(describeLaserScanProblem(scan).find("angle_increment"), std::string::npos);
}

}  // namespace
}  // namespace laser_moving_obstacles

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
