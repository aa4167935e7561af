#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {

struct BodyMaskParams {
  /// Learn which beams see the robot itself, from the first motion of the sensor.
  bool learn = true;
  /// m, only returns this near can be the robot's own body (a bumper, a mast, a wheel).
  double max_range = 1.0;
};

/// The robot's own body, learned per beam over windows of sensor motion: returns that stay at one
/// range in the scanner's frame while it moves (docs/decisions/0001). ScanPerception reads a
/// return no farther than a beam's body range as too close, like one nearer than min_range.
class BodyMask {
 public:
  explicit BodyMask(const BodyMaskParams& params = BodyMaskParams()) : params_(params) {}

  const BodyMaskParams& params() const { return params_; }
  void setParams(const BodyMaskParams& params);

  /// One scan and the sensor's pose (any fixed frame) at it; a scan of another size starts over.
  /// True on the scans that end a window (kLearningDistance or kLearningAngle) and change the mask.
  bool observe(const ScanView& scan, const Pose2& sensor_pose, const RangeNoiseModel& noise);

  /// Whether a first window has ended.
  bool learned() const { return learned_; }
  /// m per beam, once learned: returns at or nearer than this are the robot; 0 where no body.
  const std::vector<float>& bodyRanges() const { return body_ranges_; }
  /// Beams with a body range.
  std::size_t maskedBeams() const;
  /// The masked sectors in words, for the log: "3 sectors: -135.0..-120.2 deg (at most 0.41 m), ...".
  std::string describe(const ScanGeometry& geometry) const;
  /// Forgets what was learned (another scanner, another geometry).
  void reset();
  /// Forgets the current window's samples (the odometry restarted), keeping the mask.
  void restartWindow();

  /// m and rad of sensor motion over which the body is learned.
  static constexpr double kLearningDistance = 1.0;
  static constexpr double kLearningAngle = M_PI / 2.0;

 private:
  /// The window's mask; whether it differs from the previous one.
  bool finishWindow(const RangeNoiseModel& noise);
  /// m, the body's range at a beam from its near returns (sorted in place), or 0: the top of the
  /// densest band of 2 tolerances, when it holds the returns of half of the window's scans.
  float bodyRange(std::vector<float>& near_returns, const RangeNoiseModel& noise) const;

  BodyMaskParams params_;
  bool learned_ = false;
  bool started_ = false;
  Pose2 window_start_;
  /// m and rad, farthest from and most turned from the window's first pose (not a path length).
  double travelled_ = 0.0, turned_ = 0.0;
  std::size_t scans_ = 0;                  ///< of the window
  std::vector<std::vector<float>> near_returns_;  ///< per beam: the window's returns within max_range
  std::vector<std::size_t> seen_past_;  ///< per beam: the window's valid returns beyond its body range
  std::vector<std::size_t> at_body_;    ///< per beam: the window's returns no farther than its body range
  std::vector<float> body_ranges_;
};

}  // namespace laser_moving_obstacles
