// ScanPipeline against hostile input: random LaserScans (any float in every field, sizes up to
// tens of thousands of beams) mixed with realistic ones, and TF streams with non-finite, huge and
// unnormalised transforms, frame changes and time jumps. After every scan nothing may have
// crashed and every field of every output must be finite and bounded.
//
// A short run is part of the tests. A long one: LMO_FUZZ_SECONDS=600 scan_pipeline_fuzz_tests
// (scripts/fuzz SECONDS); LMO_FUZZ_SEED picks another stream.

#include <gtest/gtest.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "laser_moving_obstacles/ros/scan_pipeline.h"

namespace laser_moving_obstacles {
namespace {

/// m and m/s: transforms beyond 1e7 m are refused, but a wheel odometry that jumps 1e7 m across a
/// time jump of 2^31 s is plausible and taken; a stream of such jumps walks the pose far. What
/// must never be published is a non-finite value or one of the magnitudes that overflow squared
/// distances in float (1e19) or come from corrupt transforms (1e300).
constexpr double kOutputBound = 1e15;

/// Draws the values of a fuzzed stream.
class Draw {
 public:
  explicit Draw(unsigned seed) : random_(seed) {}

  double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(random_); }
  bool chance(double probability) { return uniform(0.0, 1.0) < probability; }
  std::size_t index(std::size_t count) { return std::uniform_int_distribution<std::size_t>(0, count - 1)(random_); }

  /// Any float: a special value, a power of ten of either sign, or a plain number.
  float anyFloat() {
    static const float kSpecial[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                                     -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::max(),
                                     -std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min(),
                                     0.f, -0.f, 1e-30f, 1e22f};
    switch (index(3)) {
      case 0: return kSpecial[index(sizeof(kSpecial) / sizeof(kSpecial[0]))];
      case 1: return static_cast<float>((chance(0.5) ? 1.0 : -1.0) * std::pow(10.0, uniform(-40.0, 38.0)));
      default: return static_cast<float>(uniform(-10.0, 10.0));
    }
  }
  /// Any double, the same way, with the range of a double.
  double anyDouble() {
    static const double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(), 1e300, -1e300, 0.0};
    switch (index(3)) {
      case 0: return kSpecial[index(sizeof(kSpecial) / sizeof(kSpecial[0]))];
      case 1: return (chance(0.5) ? 1.0 : -1.0) * std::pow(10.0, uniform(-300.0, 300.0));
      default: return uniform(-10.0, 10.0);
    }
  }

 private:
  std::mt19937 random_;
};

/// A room of `size` beams around the scanner: walls 2-8 m away with some clutter.
void fillRoom(Draw& draw, sensor_msgs::LaserScan& scan, double t) {
  const double wall = draw.uniform(2.0, 8.0);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle_min + i * static_cast<double>(scan.angle_increment);
    double range = wall / std::max(0.2, std::fabs(std::cos(angle + 0.1 * t)));
    if (draw.chance(0.02)) range = draw.uniform(0.3, range);  // clutter
    scan.ranges[i] = static_cast<float>(std::min(range, 29.0));
  }
}

/// One scan: mostly a plausible scanner's, sometimes with fields or ranges of any float.
sensor_msgs::LaserScan fuzzedScan(Draw& draw, double stamp, const std::string& frame) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp.fromSec(stamp);
  scan.header.frame_id = frame;
  const std::size_t sizes[] = {0, 1, 2, 3, 20, 181, 361, 720, 1081, 4000, 20000};
  scan.ranges.resize(draw.chance(0.9) ? sizes[3 + draw.index(6)] : sizes[draw.index(11)]);
  const double span = draw.uniform(0.5, 2.0 * M_PI);
  scan.angle_increment = static_cast<float>(span / std::max<std::size_t>(1, scan.ranges.size()));
  scan.angle_min = static_cast<float>(-0.5 * span);
  scan.angle_max = static_cast<float>(scan.angle_min + span);
  scan.range_min = 0.02f;
  scan.range_max = 30.f;
  fillRoom(draw, scan, stamp);
  if (draw.chance(0.1)) scan.angle_increment = -scan.angle_increment;
  if (draw.chance(0.05)) scan.angle_min = draw.anyFloat();
  if (draw.chance(0.05)) scan.angle_increment = draw.anyFloat();
  if (draw.chance(0.05)) scan.range_min = draw.anyFloat();
  if (draw.chance(0.1)) scan.range_max = draw.chance(0.5) ? std::numeric_limits<float>::max() : draw.anyFloat();
  if (draw.chance(0.1)) {
    const float everywhere = draw.anyFloat();  // every range one value (0, 1e22, NaN, ...)
    for (float& range : scan.ranges) range = everywhere;
  } else if (draw.chance(0.2)) {
    for (float& range : scan.ranges)
      if (draw.chance(0.3)) range = draw.anyFloat();
  }
  return scan;
}

/// A transform of a fuzzed stream: the true one, or one with any double in some of its fields.
geometry_msgs::Transform fuzzedTransform(Draw& draw, double x, double y, double yaw) {
  geometry_msgs::Transform transform;
  transform.translation.x = x;
  transform.translation.y = y;
  transform.rotation.z = std::sin(0.5 * yaw);
  transform.rotation.w = std::cos(0.5 * yaw);
  if (draw.chance(0.05)) transform.translation.x = draw.anyDouble();
  if (draw.chance(0.05)) transform.translation.y = draw.anyDouble();
  if (draw.chance(0.02)) transform.translation.z = draw.anyDouble();
  if (draw.chance(0.03)) transform.rotation.z = draw.anyDouble();
  if (draw.chance(0.03)) transform.rotation.w = draw.anyDouble();
  return transform;
}

void setTransform(tf2::BufferCore& tf, const geometry_msgs::Transform& transform, const std::string& parent,
                  const std::string& child, double stamp, bool is_static) {
  geometry_msgs::TransformStamped stamped;
  stamped.header.stamp.fromSec(stamp);
  stamped.header.frame_id = parent;
  stamped.child_frame_id = child;
  stamped.transform = transform;
  tf.setTransform(stamped, "fuzz", is_static);  // tf2 itself refuses NaN and says so on stderr
}

bool bounded(double value) { return std::isfinite(value) && std::fabs(value) <= kOutputBound; }

void expectBoundedPoint(const geometry_msgs::Point& point, const std::string& what) {
  EXPECT_TRUE(bounded(point.x) && bounded(point.y) && bounded(point.z))
      << what << " (" << point.x << ", " << point.y << ", " << point.z << ")";
}

/// Every number a user reads from the two main outputs is finite and bounded.
void expectBoundedOutputs(const ScanPipeline& pipeline, const ros::Time& stamp, const std::string& where) {
  const MovingObstacleArrayPtr array = pipeline.makeObstacles(stamp);
  expectBoundedPoint(array->sensor_pose.position, where + " sensor_pose");
  for (const MovingObstacle& obstacle : array->obstacles) {
    expectBoundedPoint(obstacle.position, where + " obstacle position");
    EXPECT_TRUE(bounded(obstacle.velocity.x) && bounded(obstacle.velocity.y)) << where << " obstacle velocity";
    for (const float value : obstacle.velocity_covariance) EXPECT_TRUE(bounded(value)) << where << " velocity covariance";
    EXPECT_TRUE(bounded(obstacle.confidence) && bounded(obstacle.displacement)) << where;
    for (const auto& point : obstacle.significant_points) expectBoundedPoint(point, where + " significant point");
    for (const auto& point : obstacle.outline) expectBoundedPoint(point, where + " outline");
  }
  const nav_msgs::OdometryPtr odometry = pipeline.makeOdometry(stamp);
  expectBoundedPoint(odometry->pose.pose.position, where + " laser_odom position");
  const auto& q = odometry->pose.pose.orientation;
  EXPECT_TRUE(bounded(q.x) && bounded(q.y) && bounded(q.z) && bounded(q.w)) << where << " laser_odom orientation";
  for (const double value : odometry->pose.covariance) EXPECT_TRUE(std::isfinite(value)) << where << " pose covariance";
  for (const double value : odometry->twist.covariance) EXPECT_TRUE(std::isfinite(value)) << where << " twist covariance";
  const auto& twist = odometry->twist.twist;
  EXPECT_TRUE(bounded(twist.linear.x) && bounded(twist.linear.y) && bounded(twist.angular.z)) << where << " twist";
}

/// Drives one pipeline with a fuzzed stream until `scans` scans or `seconds` have passed.
std::size_t fuzzPipeline(unsigned seed, std::size_t scans, double seconds) {
  Draw draw(seed);
  tf2::BufferCore tf(ros::Duration(30.0));
  PipelineSettings settings;
  ScanPipeline pipeline(DetectorParams(), settings);
  double stamp = 1000.0, x = 0.0, y = 0.0, yaw = 0.0;
  std::string frame = "laser";
  setTransform(tf, fuzzedTransform(draw, 0.2, 0.0, 0.0), "base_link", frame, stamp, true);
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0;
  for (; done < scans; ++done) {
    if (seconds > 0.0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) break;
    const double dice = draw.uniform(0.0, 1.0);
    if (dice < 0.01) stamp -= draw.uniform(0.0, 100.0);                     // time goes backwards
    else if (dice < 0.015) stamp += std::pow(2.0, 31) + draw.uniform(0.0, 1e9);  // beyond tf2's durations
    else if (dice < 0.02) stamp += draw.uniform(1.0, 20.0);                  // a gap
    else stamp += draw.chance(0.01) ? 0.0 : 0.025;
    if (stamp < 1.0 || stamp > 4e9) stamp = 1000.0;  // within ros::Time
    if (draw.chance(0.005)) {
      frame = draw.chance(0.5) ? "laser" : "other_laser";
      setTransform(tf, fuzzedTransform(draw, 0.1, 0.1, 0.3), "base_link", frame, stamp, true);
    }
    x += 0.02 * std::cos(yaw);
    y += 0.02 * std::sin(yaw);
    yaw += 0.01;
    if (draw.chance(0.9)) setTransform(tf, fuzzedTransform(draw, x, y, yaw), "odom", "base_link", stamp, false);
    const sensor_msgs::LaserScan scan = fuzzedScan(draw, stamp, frame);
    if (!pipeline.process(scan, tf, true)) continue;
    expectBoundedOutputs(pipeline, scan.header.stamp, "seed " + std::to_string(seed) + " scan " + std::to_string(done));
    if (::testing::Test::HasFailure()) break;
  }
  return done;
}

unsigned seedFromEnvironment(unsigned fallback) {
  const char* seed = std::getenv("LMO_FUZZ_SEED");
  return seed ? static_cast<unsigned>(std::strtoul(seed, nullptr, 10)) : fallback;
}

TEST(ScanPipelineFuzz, HostileScansAndTransformsNeverCrashOrGiveNonFiniteOutputs) {
  const char* seconds = std::getenv("LMO_FUZZ_SECONDS");
  if (seconds) {
    // The long run: new streams until the time is up.
    const double budget = std::strtod(seconds, nullptr);
    const auto start = std::chrono::steady_clock::now();
    std::size_t total = 0;
    for (unsigned seed = seedFromEnvironment(1);; ++seed) {
      const double left = budget - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0.0 || HasFailure()) break;
      total += fuzzPipeline(seed, 2000, left);
    }
    std::printf("fuzzed %zu scans in %.0f s\n", total, budget);
    return;
  }
  for (unsigned seed = 1; seed <= 6; ++seed) fuzzPipeline(seedFromEnvironment(seed), 300, 0.0);
}

/// The bag's /tf and /tf_static into `tf`, as process_bag loads them.
void loadBagTransforms(const rosbag::Bag& bag, tf2::BufferCore& tf) {
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static"}));
  for (const rosbag::MessageInstance& message : view) {
    const tf2_msgs::TFMessage::ConstPtr transforms = message.instantiate<tf2_msgs::TFMessage>();
    if (!transforms) continue;
    for (const geometry_msgs::TransformStamped& transform : transforms->transforms)
      tf.setTransform(transform, "bag", message.getTopic() == "/tf_static");
  }
}

// A recorded stream that crashed the pipeline inside MRPT's ICP (non-finite and 1e300 wheel
// odometry next to scans of odd geometry), kept in the project's shared data.
TEST(ScanPipelineFuzz, RecordedCrashWithNonFiniteWheelOdometry) {
  const char* shared = std::getenv("LMO_SHARED");
  const std::string path = std::string(shared ? shared : "../shared") + "/data/fuzz/process_bag_segfault_nonfinite_tf.bag";
  if (!std::ifstream(path).good()) GTEST_SKIP() << "recording not found: " << path << " (set LMO_SHARED)";
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  tf2::BufferCore tf(ros::Duration(1e4));
  loadBagTransforms(bag, tf);
  ScanPipeline pipeline{DetectorParams(), PipelineSettings()};
  std::size_t scans = 0, processed = 0;
  for (const rosbag::MessageInstance& message : rosbag::View(bag, rosbag::TopicQuery("/scan"))) {
    const sensor_msgs::LaserScan::ConstPtr scan = message.instantiate<sensor_msgs::LaserScan>();
    ASSERT_TRUE(scan);
    ++scans;
    if (!pipeline.process(*scan, tf, true)) {
      EXPECT_FALSE(pipeline.notes().skipped.empty()) << "scan " << scans << " skipped without a reason";
      continue;
    }
    ++processed;
    expectBoundedOutputs(pipeline, scan->header.stamp, "scan " + std::to_string(scans));
  }
  EXPECT_EQ(scans, 26u);
  EXPECT_GE(processed, 5u);  // the scans of valid geometry
}

}  // namespace
}  // namespace laser_moving_obstacles

int main(int argc, char** argv) {
  ros::Time::init();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
