#include "laser_moving_obstacles/ros/transform_check.h"

#include <cmath>
#include <sstream>

namespace laser_moving_obstacles {

std::string describeTransformProblem(const geometry_msgs::Transform& transform) {
  const geometry_msgs::Vector3& t = transform.translation;
  const geometry_msgs::Quaternion& q = transform.rotation;
  std::ostringstream problem;
  if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z)) {
    problem << "translation (" << t.x << ", " << t.y << ", " << t.z << ") is not finite";
  } else if (std::fabs(t.x) > kMaxTransformTranslation || std::fabs(t.y) > kMaxTransformTranslation ||
             std::fabs(t.z) > kMaxTransformTranslation) {
    problem << "translation (" << t.x << ", " << t.y << ", " << t.z << ") m is beyond "
            << kMaxTransformTranslation << " m";
  } else {
    // A unit quaternion within what float rounding and tf2's interpolation leave.
    const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (!(std::fabs(norm - 1.0) <= 0.01)) {
      problem << "rotation quaternion (" << q.x << ", " << q.y << ", " << q.z << ", " << q.w
              << ") is not of unit length";
    }
  }
  return problem.str();
}

}  // namespace laser_moving_obstacles
