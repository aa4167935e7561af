#pragma once

#include <string>

#include "laser_moving_obstacles/core/pose2.h"

namespace laser_moving_obstacles {

/// The wheel odometry's systematic error, measured against the laser odometry's accepted motions:
/// how much farther the wheels report than the scans show, and how fast their heading drifts.
struct WheelDriftEstimate {
  bool known = false;          ///< enough travel measured (kMinTravel)
  double scale_error = 0.0;    ///< relative: wheel distance / laser distance - 1
  double heading_drift = 0.0;  ///< rad per metre travelled: wheel turn minus laser turn
  double travel = 0.0;         ///< m of laser motion the estimate weighs (at most about kMemory)
};

/// For diagnostics and logs, e.g. "wheels report 9.1 % too far, turn 1.4 deg/m too much (last 20 m)".
std::string describe(const WheelDriftEstimate& drift);

/// Accumulates wheel and laser motions of the same scans, forgetting exponentially with the
/// distance travelled, so that the estimate follows a change of floor or load.
class WheelDrift {
 public:
  static constexpr double kMemory = 20.0;    ///< m: motions this far back weigh 1/e
  static constexpr double kMinTravel = 2.0;  ///< m before the estimate is known

  /// One scan's motion from the wheels and from the laser odometry (same frame and interval).
  void add(const Pose2& wheel_motion, const Pose2& laser_motion);
  WheelDriftEstimate estimate() const;
  void reset() { *this = WheelDrift(); }

 private:
  double wheel_distance_ = 0.0, laser_distance_ = 0.0, turn_difference_ = 0.0;
};

}  // namespace laser_moving_obstacles
