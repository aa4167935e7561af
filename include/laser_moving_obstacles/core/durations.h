#pragma once

namespace laser_moving_obstacles {

/// s, durations are compared with the rules' thresholds to within this much, so that a duration
/// summed from stamps of any clock reaches them alike (docs/decisions/0011).
constexpr double kDurationTolerance = 1e-4;

/// Whether `duration` (s) reaches `threshold` (s).
inline bool reaches(double duration, double threshold) { return duration >= threshold - kDurationTolerance; }

/// Whether `duration` (s) is longer than `threshold` (s), beyond the tolerance.
inline bool exceeds(double duration, double threshold) { return duration > threshold + kDurationTolerance; }

/// Whether `elapsed` (s) is within `limit` (s).
inline bool within(double elapsed, double limit) { return elapsed <= limit + kDurationTolerance; }

}  // namespace laser_moving_obstacles
