#pragma once

#include <geometry_msgs/Transform.h>

#include <string>

namespace laser_moving_obstacles {

/// m: farther than any odometry frame reaches from its origin (the Earth's radius is 6.4e6 m).
/// A translation beyond it is corrupt data, not a pose.
constexpr double kMaxTransformTranslation = 1e7;

/// Why a transform read from TF cannot be used (a non-finite or astronomically large translation,
/// a quaternion that is not finite or far from unit length), or an empty string when it can.
/// tf2 refuses NaN but stores infinities and unnormalised quaternions.
std::string describeTransformProblem(const geometry_msgs::Transform& transform);

}  // namespace laser_moving_obstacles
