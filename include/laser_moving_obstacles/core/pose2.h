#pragma once

#include <Eigen/Core>
#include <cmath>

namespace laser_moving_obstacles {

/// rad, an angle wrapped into (-pi, pi].
inline double wrapAngle(double angle) {
  angle = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (angle <= 0.0) angle += 2.0 * M_PI;
  return angle - M_PI;
}

/// SE(2): the pose of a frame B in a frame A (m, rad), mapping coordinates in B to those in A.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Pose2() = default;
  Pose2(double x_, double y_, double yaw_) : x(x_), y(y_), yaw(yaw_) {}

  /// The pose of C in A, given this = pose of B in A and `other` = pose of C in B.
  Pose2 operator*(const Pose2& other) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Pose2(x + c * other.x - s * other.y, y + s * other.x + c * other.y,
                 wrapAngle(yaw + other.yaw));
  }
  /// The pose of A in B.
  Pose2 inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Pose2(-c * x - s * y, s * x - c * y, wrapAngle(-yaw));
  }
  /// A point given in B, in A.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Eigen::Vector2d(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y());
  }
  /// A vector (a displacement, a velocity) given in B, in A.
  Eigen::Vector2d rotate(const Eigen::Vector2d& v) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
  }
  /// m, length of the translation.
  double distance() const { return std::hypot(x, y); }
};

}  // namespace laser_moving_obstacles
