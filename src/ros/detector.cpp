#include "laser_moving_obstacles/ros/detector.h"

#include <exception>

#include "laser_moving_obstacles/core/perception_params_check.h"
#include "laser_moving_obstacles/ros/perception_parameters.h"
#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/scan_markers.h"

namespace laser_moving_obstacles {

Detector::Detector(ros::NodeHandle nh, ros::NodeHandle private_nh, std::string name)
    : nh_(nh), private_nh_(private_nh), name_(std::move(name)) {
  PerceptionParams params = loadPerceptionParams(private_nh_);
  const std::string problem = describePerceptionParamsProblem(params);
  if (!problem.empty()) {
    ROS_ERROR("[%s] invalid parameter %s; using the defaults for all perception parameters",
              name_.c_str(), problem.c_str());
    params = PerceptionParams();
  }
  perception_.setParams(params);
  private_nh_.param("marker_lifetime", marker_lifetime_, marker_lifetime_);
  if (!(marker_lifetime_ >= 0.0)) {
    ROS_ERROR("[%s] invalid parameter marker_lifetime = %f: must be >= 0 s; using 0.5", name_.c_str(),
              marker_lifetime_);
    marker_lifetime_ = 0.5;
  }

  // Advertise before subscribing, so the first scan's results have somewhere to go.
  markers_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("markers", 5);
  scan_subscriber_ = nh_.subscribe("scan", 5, &Detector::scanCallback, this);
}

void Detector::scanCallback(const sensor_msgs::LaserScan::ConstPtr& scan) {
  try {
    processScan(*scan);
  } catch (const std::exception& error) {
    ROS_ERROR_THROTTLE(5.0, "[%s] scan at %.3f skipped: %s", name_.c_str(), scan->header.stamp.toSec(),
                       error.what());
  } catch (...) {
    ROS_ERROR_THROTTLE(5.0, "[%s] scan at %.3f skipped: unknown error", name_.c_str(),
                       scan->header.stamp.toSec());
  }
}

void Detector::checkStream(const sensor_msgs::LaserScan& scan) {
  if (!last_frame_id_.empty() && scan.header.frame_id != last_frame_id_) {
    ROS_WARN("[%s] scan frame changed from '%s' to '%s'", name_.c_str(), last_frame_id_.c_str(),
             scan.header.frame_id.c_str());
  }
  if (last_beam_count_ != 0 && scan.ranges.size() != last_beam_count_) {
    ROS_WARN("[%s] scan size changed from %zu to %zu beams", name_.c_str(), last_beam_count_,
             scan.ranges.size());
  }
  if (!last_stamp_.isZero() && scan.header.stamp < last_stamp_) {
    ROS_WARN("[%s] time went backwards (%.3f after %.3f): starting over", name_.c_str(),
             scan.header.stamp.toSec(), last_stamp_.toSec());
  }
  const long announced = announcedBeamCount(scan);
  if (announced != static_cast<long>(scan.ranges.size()) && !warned_announced_count_) {
    ROS_WARN("[%s] scan has %zu ranges but its angle fields announce %ld; using angle_min and "
             "angle_increment", name_.c_str(), scan.ranges.size(), announced);
    warned_announced_count_ = true;
  }
  last_frame_id_ = scan.header.frame_id;
  last_beam_count_ = scan.ranges.size();
  last_stamp_ = scan.header.stamp;
}

void Detector::processScan(const sensor_msgs::LaserScan& scan) {
  const std::string problem = describeLaserScanProblem(scan);
  if (!problem.empty()) {
    ROS_WARN_THROTTLE(5.0, "[%s] scan at %.3f skipped: %s", name_.c_str(), scan.header.stamp.toSec(),
                      problem.c_str());
    return;
  }
  checkStream(scan);
  const ScanFeatures& features = perception_.process(viewOf(scan));

  if (markers_publisher_.getNumSubscribers() > 0) {
    std_msgs::Header header = scan.header;
    header.frame_id = withoutLeadingSlash(scan.header.frame_id);
    markers_publisher_.publish(makeScanMarkers(features, header, marker_lifetime_));
  }
}

}  // namespace laser_moving_obstacles
