#pragma once

#include <string>

#include "laser_moving_obstacles/core/pose2.h"

namespace laser_moving_obstacles {

/// The wheel odometry's systematic error against the laser odometry's accepted motions.
struct WheelDriftEstimate {
  bool known = false;          ///< enough travel measured (kMinTravel)
  double scale_error = 0.0;    ///< relative: wheel distance / laser distance - 1
  double heading_drift = 0.0;  ///< rad per metre travelled: wheel turn minus laser turn
  double travel = 0.0;         ///< m of laser motion the estimate weighs (at most about kMemory)
};

/// For diagnostics and logs, e.g. "wheels report 9.1 % too far, turn 1.40 deg/m too much left (last 20 m)".
std::string describe(const WheelDriftEstimate& drift);

/// Compares wheel and laser motions over segments of kSegment metres, forgetting exponentially
/// with the distance travelled.
class WheelDrift {
 public:
  static constexpr double kSegment = 0.5;    ///< m of laser motion per compared segment
  static constexpr double kMemory = 20.0;    ///< m: segments this far back weigh 1/e
  static constexpr double kMinTravel = 2.0;  ///< m before the estimate is known

  /// One scan's motion from the wheels and from the laser odometry (same frame and interval).
  void add(const Pose2& wheel_motion, const Pose2& laser_motion);
  /// A scan whose laser motion is not a measurement (a fallback): the current segment is dropped.
  void interrupt() { wheel_segment_ = laser_segment_ = Pose2(); }
  WheelDriftEstimate estimate() const;
  void reset() { *this = WheelDrift(); }

 private:
  Pose2 wheel_segment_, laser_segment_;  ///< the motions composed since the segment began
  double wheel_distance_ = 0.0, laser_distance_ = 0.0, turn_difference_ = 0.0;
};

}  // namespace laser_moving_obstacles
