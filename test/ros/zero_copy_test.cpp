// Zero-copy transport through the detector: the DetectorNodelet is loaded into this process with a
// nodelet::Loader, as a manager would, and the test publishes and subscribes in the same process.
// Run by test/ros/zero_copy.test (it needs a master).
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "laser_moving_obstacles/MovingObstacleArray.h"

namespace {

constexpr int kScans = 20;
constexpr double kScanPeriod = 0.025;  // s, stamps of a 40 Hz scanner
constexpr double kAnswerTimeout = 5.0;  // s of wall time for the detector's answer to one scan

/// Range from (0, 0) along `angle` to the walls of an axis-aligned room [x_min, x_max] x [y_min, y_max].
float roomRange(double angle) {
  const double x_min = -3.0, x_max = 5.0, y_min = -2.0, y_max = 3.5;
  const double c = std::cos(angle), s = std::sin(angle);
  double range = 1e9;
  if (c > 1e-9) range = std::min(range, x_max / c);
  if (c < -1e-9) range = std::min(range, x_min / c);
  if (s > 1e-9) range = std::min(range, y_max / s);
  if (s < -1e-9) range = std::min(range, y_min / s);
  return static_cast<float>(range);
}

/// What happened to one published scan object after the test let go of it.
struct ScanFate {
  std::atomic<bool> destroyed{false};
  std::thread::id destroyed_in;
};

/// A LaserScan of the room, 270 deg at 0.25 deg, whose destruction is recorded in `fate`.
sensor_msgs::LaserScanPtr makeRoomScan(const ros::Time& stamp, ScanFate& fate) {
  sensor_msgs::LaserScanPtr scan(new sensor_msgs::LaserScan, [&fate](sensor_msgs::LaserScan* message) {
    fate.destroyed_in = std::this_thread::get_id();
    fate.destroyed = true;
    delete message;
  });
  scan->header.stamp = stamp;
  scan->header.frame_id = "laser";
  scan->angle_increment = static_cast<float>(M_PI / 720.0);
  scan->angle_min = static_cast<float>(-0.75 * M_PI);
  const int beams = 1081;
  scan->angle_max = scan->angle_min + (beams - 1) * scan->angle_increment;
  scan->scan_time = kScanPeriod;
  scan->range_min = 0.05f;
  scan->range_max = 30.f;
  scan->ranges.resize(beams);
  for (int i = 0; i < beams; ++i) scan->ranges[i] = roomRange(scan->angle_min + i * scan->angle_increment);
  return scan;
}

/// The messages a subscriber's callback received, by stamp. Kept alive, so that no two of them can
/// share an address.
template <class Message>
class AddressRecorder {
 public:
  void record(const boost::shared_ptr<const Message>& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_[message->header.stamp] = message;
    changed_.notify_all();
  }
  bool waitFor(const ros::Time& stamp) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::duration<double>(kAnswerTimeout),
                             [&] { return messages_.count(stamp) > 0; });
  }
  const Message* address(const ros::Time& stamp) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_.at(stamp).get();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<ros::Time, boost::shared_ptr<const Message>> messages_;
};

class ZeroCopy : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle nh;
    scan_publisher_ = nh.advertise<sensor_msgs::LaserScan>("scan", kScans);
    // Two independent subscribers of each output, as two nodelets in the manager would be.
    for (AddressRecorder<laser_moving_obstacles::MovingObstacleArray>* recorder : {&obstacles_a_, &obstacles_b_}) {
      subscribers_.push_back(nh.subscribe<laser_moving_obstacles::MovingObstacleArray>(
          "moving_obstacles", kScans, &AddressRecorder<laser_moving_obstacles::MovingObstacleArray>::record, recorder));
    }
    for (AddressRecorder<nav_msgs::Odometry>* recorder : {&odometry_a_, &odometry_b_}) {
      subscribers_.push_back(nh.subscribe<nav_msgs::Odometry>("laser_odom", kScans,
                                                              &AddressRecorder<nav_msgs::Odometry>::record, recorder));
    }
    ASSERT_TRUE(loader_.load("/zero_copy_detector", "laser_moving_obstacles/DetectorNodelet", nodelet::M_string(),
                             nodelet::V_string()));
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (scan_publisher_.getNumSubscribers() == 0 && ros::WallTime::now() < deadline) {
      ros::WallDuration(0.01).sleep();
    }
    ASSERT_GT(scan_publisher_.getNumSubscribers(), 0u) << "the detector never subscribed to scan";
  }

  nodelet::Loader loader_{false};  // in this process, without the load/unload services
  ros::Publisher scan_publisher_;
  std::vector<ros::Subscriber> subscribers_;
  AddressRecorder<laser_moving_obstacles::MovingObstacleArray> obstacles_a_, obstacles_b_;
  AddressRecorder<nav_msgs::Odometry> odometry_a_, odometry_b_;
};

// (b) The scan reaches the detector as the published object, and (a) every output reaches every
// subscriber as the one object the detector published.
TEST_F(ZeroCopy, ScanAndOutputsPassAsSharedPointers) {
  std::vector<ScanFate> fates(kScans);
  std::vector<long> held_after_publish(kScans);
  std::vector<ros::Time> stamps;
  for (int i = 0; i < kScans; ++i) {
    const ros::Time stamp(1000.0 + i * kScanPeriod);
    sensor_msgs::LaserScanPtr scan = makeRoomScan(stamp, fates[i]);
    scan_publisher_.publish(scan);
    // Serialized, the publisher would keep no reference; passed in process, the detector's
    // subscription queue (then its callback) holds this very object.
    held_after_publish[i] = scan.use_count();
    scan.reset();
    stamps.push_back(stamp);
    ASSERT_TRUE(obstacles_a_.waitFor(stamp)) << "no moving_obstacles for scan " << i;
    ASSERT_TRUE(obstacles_b_.waitFor(stamp) && odometry_a_.waitFor(stamp) && odometry_b_.waitFor(stamp));
  }

  // (b) A scan the test let go of right after publishing lives on in the detector's thread, and is
  // destroyed there once its callback returns: nothing serialized or copied it. Each scan is a
  // race the detector wins when it has finished the scan before the test thread looks (the test
  // thread preempted on a loaded machine): a scan published by value is never held, so 0 of
  // kScans; passed as a pointer, most are. Half of them separates the two with a wide margin.
  const std::thread::id test_thread = std::this_thread::get_id();
  int held_by_detector = 0, destroyed_by_detector = 0;
  for (int i = 0; i < kScans; ++i) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(kAnswerTimeout);
    while (!fates[i].destroyed && ros::WallTime::now() < deadline) ros::WallDuration(0.001).sleep();
    EXPECT_TRUE(fates[i].destroyed) << "scan " << i << " was never released";
    held_by_detector += held_after_publish[i] >= 2;
    destroyed_by_detector += fates[i].destroyed && fates[i].destroyed_in != test_thread;
  }
  EXPECT_GE(held_by_detector, kScans / 2);
  EXPECT_GE(destroyed_by_detector, kScans / 2);

  // (a) Both subscribers of each output got the same object, a new one for every scan.
  std::vector<const void*> distinct;
  for (const ros::Time& stamp : stamps) {
    EXPECT_EQ(obstacles_a_.address(stamp), obstacles_b_.address(stamp)) << "moving_obstacles copied at " << stamp;
    EXPECT_EQ(odometry_a_.address(stamp), odometry_b_.address(stamp)) << "laser_odom copied at " << stamp;
    distinct.push_back(obstacles_a_.address(stamp));
  }
  std::sort(distinct.begin(), distinct.end());
  EXPECT_EQ(std::unique(distinct.begin(), distinct.end()) - distinct.begin(), kScans) << "one message per scan";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "zero_copy_test");
  ros::AsyncSpinner spinner(2);  // the test's own subscribers; the nodelet has its own threads
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
