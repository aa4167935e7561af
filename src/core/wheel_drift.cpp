#include "laser_moving_obstacles/core/wheel_drift.h"

#include <cmath>
#include <cstdio>

namespace laser_moving_obstacles {

void WheelDrift::add(const Pose2& wheel_motion, const Pose2& laser_motion) {
  wheel_segment_ = wheel_segment_ * wheel_motion;
  laser_segment_ = laser_segment_ * laser_motion;
  const double travelled = laser_segment_.distance();
  if (travelled < kSegment) return;
  const double keep = std::exp(-travelled / kMemory);
  wheel_distance_ = keep * wheel_distance_ + wheel_segment_.distance();
  laser_distance_ = keep * laser_distance_ + travelled;
  turn_difference_ = keep * turn_difference_ + wrapAngle(wheel_segment_.yaw - laser_segment_.yaw);
  interrupt();
}

WheelDriftEstimate WheelDrift::estimate() const {
  WheelDriftEstimate estimate;
  estimate.travel = laser_distance_;
  estimate.known = laser_distance_ >= kMinTravel;
  if (estimate.known) {
    estimate.scale_error = wheel_distance_ / laser_distance_ - 1.0;
    estimate.heading_drift = turn_difference_ / laser_distance_;
  }
  return estimate;
}

std::string describe(const WheelDriftEstimate& drift) {
  if (!drift.known) return "not measured yet";
  char text[128];
  std::snprintf(text, sizeof(text), "wheels report %.1f %% too %s, turn %.2f deg/m too %s (last %.0f m)",
                std::fabs(100.0 * drift.scale_error), drift.scale_error >= 0.0 ? "far" : "short",
                std::fabs(drift.heading_drift * 180.0 / M_PI), drift.heading_drift >= 0.0 ? "much left" : "much right",
                drift.travel);
  return text;
}

}  // namespace laser_moving_obstacles
