#include "laser_moving_obstacles/ros/detection_messages.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "laser_moving_obstacles/ros/scan_conversion.h"
#include "laser_moving_obstacles/ros/scan_markers.h"

namespace laser_moving_obstacles {

namespace {

// The core's states and reasons are the message's constants.
static_assert(static_cast<int>(ObstacleState::Moving) == MovingObstacle::MOVING, "states");
static_assert(static_cast<int>(ObstacleState::Static) == MovingObstacle::STATIC, "states");
static_assert(static_cast<int>(StateReason::TooYoung) == MovingObstacle::REASON_TOO_YOUNG &&
                  static_cast<int>(StateReason::Displacement) == MovingObstacle::REASON_DISPLACEMENT &&
                  static_cast<int>(StateReason::FreeSpaceEntry) == MovingObstacle::REASON_FREE_SPACE_ENTRY &&
                  static_cast<int>(StateReason::StaticSurface) == MovingObstacle::REASON_STATIC_SURFACE &&
                  static_cast<int>(StateReason::Group) == MovingObstacle::REASON_GROUP &&
                  static_cast<int>(StateReason::Parts) == MovingObstacle::REASON_PARTS &&
                  static_cast<int>(StateReason::Hidden) == MovingObstacle::REASON_HIDDEN &&
                  static_cast<int>(StateReason::SeenInPart) == MovingObstacle::REASON_SEEN_IN_PART,
              "reasons");

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

/// Sets a message's position (a Point or a Vector3, z left at 0) and orientation to a planar pose.
template <typename Position>
void setPlanarPose(const Pose2& pose, Position& position, geometry_msgs::Quaternion& orientation) {
  position.x = pose.x;
  position.y = pose.y;
  orientation = yawQuaternion(pose.yaw);
}

}  // namespace

geometry_msgs::Pose toPoseMessage(const Pose2& pose) {
  geometry_msgs::Pose message;
  setPlanarPose(pose, message.position, message.orientation);
  return message;
}

geometry_msgs::Transform toTransformMessage(const Pose2& pose) {
  geometry_msgs::Transform message;
  setPlanarPose(pose, message.translation, message.rotation);
  return message;
}

Pose2 toPose2(const geometry_msgs::Transform& transform) {
  const geometry_msgs::Quaternion& q = transform.rotation;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return Pose2(transform.translation.x, transform.translation.y, yaw);
}

bool isUpsideDown(const geometry_msgs::Transform& transform) {
  const geometry_msgs::Quaternion& q = transform.rotation;
  return 1.0 - 2.0 * (q.x * q.x + q.y * q.y) < 0.0;  // z component of the rotated z axis
}

namespace {

/// What the track says of an obstacle, in the fixed frame; a hidden object has no significant
/// points and no outline.
void describeTrack(const TrackedObject& tracked, const DetectorFrames& frames, const Eigen::Matrix2d& rotation,
                   MovingObstacle& obstacle) {
  obstacle.id = tracked.id;
  obstacle.state = static_cast<std::uint8_t>(tracked.state);
  obstacle.reason = static_cast<std::uint8_t>(tracked.reason);
  obstacle.confidence = tracked.confidence;
  obstacle.position = toPointMessage(frames.fixed_from_origin.transform(tracked.position));
  const Eigen::Vector2d velocity = frames.fixed_from_origin.rotate(tracked.velocity);
  obstacle.velocity.x = velocity.x();
  obstacle.velocity.y = velocity.y();
  const Eigen::Matrix2d covariance = rotation * tracked.velocity_covariance * rotation.transpose();
  obstacle.velocity_covariance = {static_cast<float>(covariance(0, 0)), static_cast<float>(covariance(0, 1)),
                                  static_cast<float>(covariance(1, 0)), static_cast<float>(covariance(1, 1))};
  obstacle.observations = tracked.observations;
  obstacle.displacement = static_cast<float>(tracked.displacement);
  obstacle.first_seen = ros::Time(std::max(0.0, tracked.first_seen));
}

/// The scan's view of the obstacles: its features, seen from the sensor's pose in the fixed frame.
struct SeenFrom {
  const ScanFeatures& features;
  const Pose2& sensor_pose;

  void appendOutline(const ScanObject& object, std::vector<geometry_msgs::Point>& outline) const {
    for (std::uint32_t k = object.polyline.begin; k < object.polyline.end; ++k)
      outline.push_back(
          toPointMessage(sensor_pose.transform(features.point(features.polyline_beams[k]).cast<double>())));
  }
  /// What the scan shows of an object: its significant points and outline.
  void appendObject(const TrackedObject& tracked, MovingObstacle& obstacle) const {
    const ScanObject& object = features.objects[tracked.object];
    for (std::uint32_t k = object.significant_points.begin; k < object.significant_points.end; ++k) {
      const SignificantPoint& point = features.significant_points[k];
      obstacle.significant_points.push_back(toPointMessage(sensor_pose.transform(point.position.cast<double>())));
      obstacle.apparent.push_back(point.apparent);
    }
    appendOutline(object, obstacle.outline);
  }
  /// A person's part, with its outline where the scan shows it (`seen`).
  MovingObstaclePart part(const TrackedObject& tracked, const DetectorFrames& frames, bool seen) const {
    MovingObstaclePart message;
    message.id = tracked.id;
    message.state = static_cast<std::uint8_t>(tracked.state);
    message.reason = static_cast<std::uint8_t>(tracked.reason);
    message.position = toPointMessage(frames.fixed_from_origin.transform(tracked.position));
    if (seen) appendOutline(features.objects[tracked.object], message.outline);
    return message;
  }
};

}  // namespace

MovingObstacleArrayPtr makeObstacleArray(const ScanFeatures& features, const DetectionResult& result,
                                         const DetectorFrames& frames, const ros::Time& stamp) {
  MovingObstacleArrayPtr array(new MovingObstacleArray);
  array->header.stamp = stamp;
  array->header.frame_id = frames.fixed_frame;
  const Pose2 sensor_pose = frames.sensorPose(result);
  array->sensor_pose = toPoseMessage(sensor_pose);
  if (frames.sensor_upside_down) {
    // The scanner's own frame is the upright one rolled by pi: q_yaw * q_roll(pi).
    array->sensor_pose.orientation.x = std::cos(0.5 * sensor_pose.yaw);
    array->sensor_pose.orientation.y = std::sin(0.5 * sensor_pose.yaw);
    array->sensor_pose.orientation.z = 0.0;
    array->sensor_pose.orientation.w = 0.0;
  }
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(frames.fixed_from_origin.yaw).toRotationMatrix();
  const SeenFrom scan{features, sensor_pose};

  // A person is one obstacle; the objects that are its parts are not reported on their own.
  std::vector<std::uint8_t> is_part(result.objects.size(), 0), is_hidden_part(result.hidden_objects.size(), 0);
  for (const TrackedPerson& person : result.people) {
    for (const std::uint32_t i : person.parts) is_part[i] = 1;
    for (const std::uint32_t i : person.hidden_parts) is_hidden_part[i] = 1;
  }
  array->obstacles.reserve(result.objects.size() + result.hidden_objects.size());
  for (std::size_t i = 0; i < result.objects.size(); ++i) {
    if (is_part[i]) continue;
    array->obstacles.emplace_back();
    describeTrack(result.objects[i], frames, rotation, array->obstacles.back());
    scan.appendObject(result.objects[i], array->obstacles.back());
  }
  for (const TrackedPerson& person : result.people) {
    array->obstacles.emplace_back();
    MovingObstacle& obstacle = array->obstacles.back();
    describeTrack(person.track, frames, rotation, obstacle);
    for (const std::uint32_t i : person.parts) {
      scan.appendObject(result.objects[i], obstacle);
      obstacle.parts.push_back(scan.part(result.objects[i], frames, true));
    }
    for (const std::uint32_t i : person.hidden_parts)
      obstacle.parts.push_back(scan.part(result.hidden_objects[i], frames, false));
  }
  for (std::size_t i = 0; i < result.hidden_objects.size(); ++i) {
    if (is_hidden_part[i]) continue;
    array->obstacles.emplace_back();
    describeTrack(result.hidden_objects[i], frames, rotation, array->obstacles.back());
  }
  return array;
}

nav_msgs::OdometryPtr makeLaserOdometry(const DetectionResult& result, const DetectorFrames& frames,
                                        const ros::Time& stamp, double interval) {
  nav_msgs::OdometryPtr odometry(new nav_msgs::Odometry);
  odometry->header.stamp = stamp;
  odometry->header.frame_id = frames.fixed_frame;
  odometry->child_frame_id = frames.base_frame;
  odometry->pose.pose = toPoseMessage(frames.basePose(result));

  // Covariance of (x, y, yaw), rotated from the core's origin frame into the fixed frame. The
  // base and the sensor share the heading's uncertainty; the lever arm is neglected.
  const double c = std::cos(frames.fixed_from_origin.yaw), s = std::sin(frames.fixed_from_origin.yaw);
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << c, -s, s, c;
  const Eigen::Matrix3d covariance = rotation * result.odometry.covariance * rotation.transpose();
  constexpr double kUnobserved = 1e6;
  const int index[3] = {0, 1, 5};  // x, y, yaw in ROS's (x, y, z, roll, pitch, yaw) order
  for (int d : {2, 3, 4}) {
    odometry->pose.covariance[d * 6 + d] = kUnobserved;
    odometry->twist.covariance[d * 6 + d] = kUnobserved;
  }
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) odometry->pose.covariance[index[r] * 6 + index[k]] = covariance(r, k);
  }

  // Velocity of the base origin in base_frame, from the sensor's: rotate into the base, then
  // remove the lever arm's part (omega x r).
  const Eigen::Vector3d& sensor_velocity = result.odometry.velocity;
  const double omega = sensor_velocity.z();
  const Eigen::Vector2d in_base = frames.base_from_sensor.rotate(sensor_velocity.head<2>());
  odometry->twist.twist.linear.x = in_base.x() + omega * frames.base_from_sensor.y;
  odometry->twist.twist.linear.y = in_base.y() - omega * frames.base_from_sensor.x;
  odometry->twist.twist.angular.z = omega;
  // The velocity is the last motion over the scan interval: its covariance scales by 1 / dt^2.
  const double per_interval = interval > 0.0 ? 1.0 / (interval * interval) : kUnobserved;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      odometry->twist.covariance[index[r] * 6 + index[k]] = result.odometry.motion_covariance(r, k) * per_interval;
    }
  }
  return odometry;
}

sensor_msgs::LaserScanPtr makeStaticScan(const sensor_msgs::LaserScan& scan,
                                         const std::vector<std::uint32_t>& moving_beams) {
  sensor_msgs::LaserScanPtr cleaned(new sensor_msgs::LaserScan(scan));
  cleaned->header.frame_id = withoutLeadingSlash(scan.header.frame_id);
  const float not_a_measurement = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t beam : moving_beams) {
    if (beam < cleaned->ranges.size()) cleaned->ranges[beam] = not_a_measurement;
    if (beam < cleaned->intensities.size()) cleaned->intensities[beam] = 0.f;
  }
  return cleaned;
}

namespace {

Eigen::Isometry3d isometryOf(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d isometry = Eigen::Isometry3d::Identity();
  isometry.translate(Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
  isometry.rotate(Eigen::Quaterniond(pose.orientation.w, pose.orientation.x, pose.orientation.y,
                                     pose.orientation.z).normalized());
  return isometry;
}

geometry_msgs::Pose poseOf(const Eigen::Isometry3d& isometry) {
  geometry_msgs::Pose pose;
  pose.position.x = isometry.translation().x();
  pose.position.y = isometry.translation().y();
  pose.position.z = isometry.translation().z();
  const Eigen::Quaterniond rotation(isometry.rotation());
  pose.orientation.w = rotation.w();
  pose.orientation.x = rotation.x();
  pose.orientation.y = rotation.y();
  pose.orientation.z = rotation.z();
  return pose;
}

}  // namespace

void appendObstacleMarkers(const MovingObstacleArray& obstacles, const std::string& sensor_frame,
                           double lifetime_seconds, visualization_msgs::MarkerArray& markers,
                           std::int32_t& ids_in_use) {
  const std_msgs::ColorRGBA state_colours[3] = {colourRGBA(0.6f, 0.6f, 0.6f), colourRGBA(0.2f, 0.4f, 0.9f),
                                                colourRGBA(0.9f, 0.1f, 0.1f)};
  // Points stay in the fixed frame; each marker's pose places that frame in the scan's.
  const Eigen::Isometry3d fixed_in_sensor = isometryOf(obstacles.sensor_pose).inverse();
  visualization_msgs::Marker outlines;
  outlines.header = obstacles.header;
  outlines.header.frame_id = sensor_frame;
  outlines.ns = "obstacles";
  outlines.id = 0;
  outlines.type = visualization_msgs::Marker::LINE_LIST;
  outlines.action = visualization_msgs::Marker::ADD;
  outlines.pose = poseOf(fixed_in_sensor);
  outlines.scale.x = 0.03;
  outlines.lifetime = ros::Duration(lifetime_seconds);
  std::int32_t next_id = 1;
  for (const MovingObstacle& obstacle : obstacles.obstacles) {
    const std_msgs::ColorRGBA& colour = state_colours[std::min<int>(obstacle.state, 2)];
    const auto drawOutline = [&](const std::vector<geometry_msgs::Point>& outline) {
      for (std::size_t k = 0; k + 1 < outline.size(); ++k) {
        outlines.points.push_back(outline[k]);
        outlines.points.push_back(outline[k + 1]);
        outlines.colors.push_back(colour);
        outlines.colors.push_back(colour);
      }
    };
    // A person's outline joins its legs' outlines: each leg is drawn on its own.
    if (obstacle.parts.empty()) drawOutline(obstacle.outline);
    for (const MovingObstaclePart& part : obstacle.parts) drawOutline(part.outline);
    if (obstacle.state != MovingObstacle::MOVING) continue;
    visualization_msgs::Marker arrow = outlines;
    arrow.id = next_id++;
    arrow.type = visualization_msgs::Marker::ARROW;
    arrow.points.clear();
    arrow.colors.clear();
    arrow.points.push_back(obstacle.position);
    geometry_msgs::Point tip = obstacle.position;
    tip.x += obstacle.velocity.x;  // one second ahead
    tip.y += obstacle.velocity.y;
    arrow.points.push_back(tip);
    arrow.scale.x = 0.05;
    arrow.scale.y = 0.1;
    arrow.scale.z = 0.1;
    arrow.color = state_colours[2];
    markers.markers.push_back(arrow);

    visualization_msgs::Marker label = arrow;
    label.id = next_id++;
    label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    label.points.clear();
    label.pose = poseOf(
        fixed_in_sensor * Eigen::Translation3d(obstacle.position.x, obstacle.position.y, obstacle.position.z + 0.3));
    label.scale.z = 0.2;
    label.color = colourRGBA(1.f, 1.f, 1.f);
    // Its id and why it is MOVING.
    label.text = std::to_string(obstacle.id) + " " + reasonName(static_cast<StateReason>(obstacle.reason));
    markers.markers.push_back(label);
  }
  markers.markers.push_back(outlines);
  // The arrows and labels of objects no longer MOVING.
  visualization_msgs::Marker stale;
  stale.header = outlines.header;
  stale.ns = outlines.ns;
  stale.action = visualization_msgs::Marker::DELETE;
  for (stale.id = next_id; stale.id < ids_in_use; ++stale.id) markers.markers.push_back(stale);
  ids_in_use = next_id;
}

}  // namespace laser_moving_obstacles
