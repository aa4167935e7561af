#pragma once

#include <ros/time.h>

#include <limits>
#include <string>

namespace laser_moving_obstacles {

/// Decides whether a repeated warning is logged: always when its subject differs from the last one
/// logged, else at most once per period. One per warning and per detector, unlike ROS_WARN_THROTTLE,
/// whose state is shared by every detector in a nodelet manager. Wall time, so that a simulated
/// clock jumping back does not silence it.
class WarningThrottle {
 public:
  /// `period` in s; infinity logs each subject once.
  explicit WarningThrottle(double period) : period_(period) {}
  static WarningThrottle once() { return WarningThrottle(std::numeric_limits<double>::infinity()); }

  bool shouldLog(const std::string& subject = std::string()) {
    const ros::WallTime now = ros::WallTime::now();
    if (logged_ && subject == last_subject_ && (now - last_logged_).toSec() < period_) return false;
    logged_ = true;
    last_subject_ = subject;
    last_logged_ = now;
    return true;
  }

 private:
  double period_;
  bool logged_ = false;
  std::string last_subject_;
  ros::WallTime last_logged_;
};

}  // namespace laser_moving_obstacles
