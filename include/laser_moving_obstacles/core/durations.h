#pragma once

namespace laser_moving_obstacles {

/// s. Stamps reach the core as seconds in doubles: on a robot's clock about 1.7e9 s, resolved to
/// 2.4e-7 s, so a duration summed from their differences is off by microseconds, and one that
/// should equal a threshold of the rules falls on either side of it, as the clock's value has it.
/// Durations are compared with the thresholds to within this much (far below any scanner's
/// period): eight 25 ms scans cover min_observation_time = 0.2 s whatever the clock reads.
constexpr double kDurationTolerance = 1e-4;

/// Whether `duration` (s) reaches `threshold` (s).
inline bool reaches(double duration, double threshold) { return duration >= threshold - kDurationTolerance; }

/// Whether `duration` (s) is longer than `threshold` (s), beyond the tolerance.
inline bool exceeds(double duration, double threshold) { return duration > threshold + kDurationTolerance; }

/// Whether `elapsed` (s) is within `limit` (s).
inline bool within(double elapsed, double limit) { return elapsed <= limit + kDurationTolerance; }

}  // namespace laser_moving_obstacles
