#include "laser_moving_obstacles/core/motion_classification.h"

#include <algorithm>
#include <cmath>

#include "laser_moving_obstacles/core/durations.h"

namespace laser_moving_obstacles {

namespace {

/// (m/s)^2 reported for a track whose velocity has not been observed yet.
constexpr double kUnobservedVelocityVariance = 1e4;

/// Becoming MOVING takes this many displacements in the window: their noise is estimated from
/// their residuals about the window's velocity with the lag-1 products, and for two displacements
/// the residuals are each other's negatives, so that estimate is nil (only the floor of two
/// positions' noise is left) and any jump of a few centimetres seems significant.
constexpr std::size_t kMinSamplesToBecomeMoving = 3;

/// A centroid fit needs this many positions (as the medians of MotionHistory::window do).
constexpr std::size_t kMinCentroidFitPositions = 6;

/// cos 45 deg: the centroid's velocity corroborates the displacements' within this angle.
constexpr double kCorroborationCosine = 0.70710678118654752;

/// A centroid moves steadily when its fit's speed is this many times min_speed_significance
/// standard deviations of it.
constexpr double kSteadyCentroidFactor = 2.0;

/// A young track moves fast once it has moved faster than moving_speed over this fraction of
/// min_observation_time.
constexpr double kFastYoungObservationFraction = 0.5;

/// Standard normal cumulative distribution.
double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double medianOfThree(double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }

/// Component-wise median of three positions.
Eigen::Vector2d medianOfThree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return Eigen::Vector2d(medianOfThree(a.x(), b.x(), c.x()), medianOfThree(a.y(), b.y(), c.y()));
}

MotionEstimate unobserved() {
  MotionEstimate estimate;
  estimate.velocity_covariance = Eigen::Matrix2d::Identity() * kUnobservedVelocityVariance;
  return estimate;
}

}  // namespace

const char* reasonName(StateReason reason) {
  switch (reason) {
    case StateReason::TooYoung: return "too young";
    case StateReason::Displacement: return "displacement";
    case StateReason::FreeSpaceEntry: return "free space entry";
    case StateReason::StaticSurface: return "static surface";
    case StateReason::Group: return "group";
    case StateReason::Parts: return "parts";
    case StateReason::Hidden: return "hidden";
    case StateReason::SeenInPart: return "seen in part";
  }
  return "unknown reason";
}

double fastYoungObservationTime(const MotionClassificationParams& params) {
  return kFastYoungObservationFraction * params.min_observation_time;
}

bool movesFastWhileYoung(const MotionClassificationParams& params, double duration, double speed) {
  return reaches(duration, fastYoungObservationTime(params)) && speed > params.moving_speed;
}

MotionHistory::VelocityTrend MotionHistory::velocityTrend(const WindowMotion& window, double min_significance,
                                                         bool slowing_is_motion) const {
  // Least squares of the samples' velocities, weighted by their durations, on a line in time:
  // d_i = (v + a (t_i - t_mean)) dt_i. The line keeps the window's mean velocity v = sum / duration.
  VelocityTrend trend;
  if (window.count == 0 || window.duration <= 0.0) return trend;
  trend.mean_time = window.duration_weighted_stamps / window.duration;
  if (window.count < 4) return trend;
  const double mean_time = trend.mean_time;
  Eigen::Vector2d numerator = Eigen::Vector2d::Zero();
  double denominator = 0.0, lever_squares = 0.0;
  for (std::size_t i = window.first; i < samples_.size(); ++i) {
    const double lever = samples_[i].stamp - mean_time;
    numerator += lever * samples_[i].displacement;
    denominator += samples_[i].duration * lever * lever;
    lever_squares += lever * lever;
  }
  if (denominator <= 0.0) return trend;
  const Eigen::Vector2d velocity = window.sum / window.duration;
  const Eigen::Vector2d acceleration = numerator / denominator;
  if (acceleration.dot(velocity) <= 0.0 && !slowing_is_motion) return trend;
  // Its standard deviation from the scatter about the line (two components, two parameters).
  double residual_squares = 0.0;
  for (std::size_t i = window.first; i < samples_.size(); ++i) {
    const double lever = samples_[i].stamp - mean_time;
    const Eigen::Vector2d expected = (velocity + acceleration * lever) * samples_[i].duration;
    residual_squares += (samples_[i].displacement - expected).squaredNorm();
  }
  const double sample_variance = residual_squares / (2.0 * static_cast<double>(window.count - 2));
  const double acceleration_sigma = std::sqrt(sample_variance * lever_squares) / denominator;
  if (acceleration.norm() > min_significance * acceleration_sigma) trend.acceleration = acceleration;
  return trend;
}

void MotionHistory::shiftStartPositions(const Eigen::Vector2d& jump) {
  const auto end = samples_.end();
  for (auto sample = samples_.begin() + static_cast<long>(first_kept_); sample != end; ++sample)
    sample->start_position += jump;
}

void MotionHistory::expire(double stamp, const MotionClassificationParams& params) {
  std::size_t first = first_kept_;
  if (params.mode == ClassificationMode::PaperFaithful) {
    const std::size_t window = static_cast<std::size_t>(std::max(1, params.paper_window_scans));
    if (size() > window) first = samples_.size() - window;
  } else {
    const double kept = std::max(params.window_duration, params.gait_cycle_duration);
    while (first < samples_.size() && reaches(stamp - samples_[first].stamp, kept)) ++first;
  }
  first_kept_ = first;
  if (first_kept_ > 0 && 2 * first_kept_ >= samples_.size()) {
    samples_.erase(samples_.begin(), samples_.begin() + static_cast<long>(first_kept_));
    first_kept_ = 0;
  }
}

std::size_t MotionHistory::firstAfter(double since) const {
  // One stamped at `since` (to within the tolerance) covers the time before it. The stamps only
  // grow (a tracker resets when time goes backwards).
  const double after = since + kDurationTolerance;
  // A window as long as the history expire() keeps (the gait cycle's) holds every kept sample.
  if (first_kept_ == samples_.size() || samples_[first_kept_].stamp > after) return first_kept_;
  return static_cast<std::size_t>(
      std::partition_point(samples_.begin() + static_cast<long>(first_kept_) + 1, samples_.end(),
                           [after](const DisplacementSample& sample) { return sample.stamp <= after; }) -
      samples_.begin());
}

WindowMotion MotionHistory::window(double since, const Eigen::Vector2d& position) const {
  return windowFrom<true>(firstAfter(since), position);
}

template <bool with_largest>
WindowMotion MotionHistory::windowFrom(std::size_t first, const Eigen::Vector2d& position) const {
  WindowMotion motion;
  motion.first = first;
  // One pass over the window, in locals that stay in registers. The durations of the samples but
  // the first and the last are summed as well, for the centroid's speed below.
  const DisplacementSample* samples = samples_.data();
  const std::size_t size = samples_.size();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double duration_sum = 0.0, inner_duration = 0.0, weighted_stamps = 0.0, largest_squared = -1.0;
  std::size_t real_samples = 0, largest = first;
  const auto add = [&](std::size_t i) {
    const DisplacementSample& sample = samples[i];
    sum += sample.displacement;
    duration_sum += sample.duration;
    weighted_stamps += sample.duration * sample.stamp;
    real_samples += sample.real ? 1 : 0;
    if (with_largest) {
      const double squared = sample.displacement.squaredNorm();
      if (squared > largest_squared) {
        largest_squared = squared;
        largest = i;
      }
    }
  };
  if (first < size) {
    add(first);
    for (std::size_t i = first + 1; i + 1 < size; ++i) {
      add(i);
      inner_duration += samples[i].duration;
    }
    if (first + 1 < size) add(size - 1);
  }
  motion.sum = sum;
  motion.duration = duration_sum;
  motion.duration_weighted_stamps = weighted_stamps;
  motion.real_samples = real_samples;
  if (with_largest && largest < size) {
    motion.largest_displacement = samples[largest].displacement;
    motion.largest_duration = samples[largest].duration;
  }
  motion.count = size - first;
  if (motion.count > 0 && motion.duration > 0.0) {
    // The positions of the window's scans are the samples' start positions, then `position`. Each
    // end is the median of its three nearest positions where there are that many, so that one
    // outlying centroid (an object first seen half hidden) does not make it move.
    const std::size_t positions = motion.count + 1;
    const auto at = [&](std::size_t i) -> Eigen::Vector2d {
      return i < motion.count ? samples[first + i].start_position : position;
    };
    Eigen::Vector2d start = at(0), end = position;
    double duration = motion.duration;
    if (positions >= 6) {
      // The medians stand for the second and the last but one position.
      start = medianOfThree(at(0), at(1), at(2));
      end = medianOfThree(at(positions - 3), at(positions - 2), at(positions - 1));
      duration = inner_duration;
    }
    motion.centroid_speed = duration > 0.0 ? (end - start).norm() / duration : 0.0;
  }
  return motion;
}

CentroidFit MotionHistory::fitCentroid(const WindowMotion& window, const Eigen::Vector2d& position,
                                       double stamp, double position_sigma) const {
  CentroidFit fit;
  const std::size_t positions = window.count + 1;
  if (window.count == 0 || positions < kMinCentroidFitPositions) return fit;
  const auto position_at = [&](std::size_t i) -> const Eigen::Vector2d& {
    return i < window.count ? samples_[window.first + i].start_position : position;
  };
  const auto time_at = [&](std::size_t i) {
    return i < window.count ? samples_[window.first + i].stamp - samples_[window.first + i].duration : stamp;
  };
  double mean_time = 0.0;
  Eigen::Vector2d mean_position = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < positions; ++i) {
    mean_time += time_at(i);
    mean_position += position_at(i);
  }
  mean_time /= static_cast<double>(positions);
  mean_position /= static_cast<double>(positions);
  double time_squares = 0.0;
  Eigen::Vector2d time_position = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < positions; ++i) {
    const double lever = time_at(i) - mean_time;
    time_squares += lever * lever;
    time_position += lever * (position_at(i) - mean_position);
  }
  if (time_squares <= 0.0) return fit;
  fit.velocity = time_position / time_squares;
  double residual_squares = 0.0;
  for (std::size_t i = 0; i < positions; ++i)
    residual_squares += (position_at(i) - mean_position - fit.velocity * (time_at(i) - mean_time)).squaredNorm();
  // Two components, two parameters each.
  const double scatter = residual_squares / (2.0 * static_cast<double>(positions - 2));
  const double variance = std::max(scatter, 0.25 * position_sigma * position_sigma);
  fit.velocity_sigma = std::sqrt(variance / time_squares);
  fit.valid = true;
  return fit;
}

MotionHistory::CentroidAgreement MotionHistory::centroidAgreement(const MotionClassificationParams& params,
                                                                 const WindowMotion& window, double stamp,
                                                                 const Eigen::Vector2d& position) const {
  const Eigen::Vector2d& sum = window.sum;
  if (sum.norm() <= 0.0) return CentroidAgreement::None;
  const CentroidFit centroid = fitCentroid(window, position, stamp, params.position_sigma);
  const double centroid_speed = centroid.velocity.norm();
  if (!centroid.valid || centroid_speed <= params.moving_speed ||
      centroid.velocity.dot(sum) <= kCorroborationCosine * centroid_speed * sum.norm())
    return CentroidAgreement::None;
  if (centroid_speed > kSteadyCentroidFactor * params.min_speed_significance * centroid.velocity_sigma)
    return CentroidAgreement::Steady;
  if (centroid_speed > params.min_speed_significance * centroid.velocity_sigma) return CentroidAgreement::Significant;
  return CentroidAgreement::None;
}

MotionEstimate MotionHistory::classify(const MotionClassificationParams& params, double stamp,
                                       const Eigen::Vector2d& position, double first_seen,
                                       std::uint32_t observations, ObstacleState previous,
                                       RealSupport real_support, bool centroid_corroborates,
                                       double intact_since) const {
  // The paper's window is a count of scans, which expire() keeps.
  const bool paper_mode = params.mode == ClassificationMode::PaperFaithful;
  const double window_start = paper_mode ? -INFINITY : stamp - params.window_duration;
  MotionEstimate estimate = classifySince(params, window_start, stamp, position, first_seen, observations,
                                          previous, real_support, centroid_corroborates);
  if (paper_mode || estimate.state != ObstacleState::Moving || previous == ObstacleState::Moving ||
      intact_since <= window_start)
    return estimate;
  // The object was seen in part early in the window: the displacements since it is seen intact
  // must show the motion on their own.
  const MotionEstimate intact = classifySince(params, intact_since, stamp, position, first_seen, observations,
                                              previous, real_support, centroid_corroborates);
  if (intact.state != ObstacleState::Moving) {
    estimate.state = ObstacleState::Static;
    estimate.reason = StateReason::SeenInPart;
    estimate.confidence = intact.state == ObstacleState::Static ? intact.confidence : 0.5f;
  }
  return estimate;
}

Eigen::Matrix2d MotionHistory::sumCovariance(const WindowMotion& window, const Eigen::Vector2d& velocity,
                                             const VelocityTrend& trend, double position_sigma) const {
  // The lag-0 sum of e_i e_i^T and the lag-1 sum of (e_i e_(i-1)^T + e_(i-1) e_i^T) / 2 are
  // symmetric: their diagonal and one off-diagonal entry are summed (the lag-1 diagonal's halved
  // sum of two equal products is one of them exactly).
  double lag0_xx = 0.0, lag0_xy = 0.0, lag0_yy = 0.0, lag1_xx = 0.0, lag1_xy = 0.0, lag1_yy = 0.0;
  Eigen::Vector2d previous_residual = Eigen::Vector2d::Zero();
  for (std::size_t i = window.first; i < samples_.size(); ++i) {
    const DisplacementSample& sample = samples_[i];
    const Eigen::Vector2d expected =
        (velocity + trend.acceleration * (sample.stamp - trend.mean_time)) * sample.duration;
    const Eigen::Vector2d residual = sample.displacement - expected;
    const double x = residual.x(), y = residual.y();
    lag0_xx += x * x;
    lag0_xy += x * y;
    lag0_yy += y * y;
    if (i > window.first) {
      const double previous_x = previous_residual.x(), previous_y = previous_residual.y();
      lag1_xx += x * previous_x;
      lag1_xy += 0.5 * (x * previous_y + previous_x * y);
      lag1_yy += y * previous_y;
    }
    previous_residual = residual;
  }
  const double position_variance = position_sigma * position_sigma;
  Eigen::Matrix2d sum_covariance;
  sum_covariance << lag0_xx + 2.0 * lag1_xx, lag0_xy + 2.0 * lag1_xy, lag0_xy + 2.0 * lag1_xy,
      lag0_yy + 2.0 * lag1_yy;
  // Keep it positive: no less than the floor along either principal direction.
  const double a = sum_covariance(0, 0), b = sum_covariance(0, 1), c = sum_covariance(1, 1);
  const double smallest = 0.5 * (a + c) - std::hypot(0.5 * (a - c), b);
  if (smallest < 0.0) sum_covariance -= smallest * Eigen::Matrix2d::Identity();
  sum_covariance += 2.0 * position_variance * Eigen::Matrix2d::Identity();
  return sum_covariance;
}

namespace {

/// Eq. 16 as printed: with at least paper_min_observations, MOVING when the summed displacement
/// (of standard deviation `sum_sigma`, m) exceeds paper_displacement_threshold.
void classifyAsPrinted(const MotionClassificationParams& params, std::uint32_t observations, double sum_sigma,
                       MotionEstimate& estimate) {
  if (observations < static_cast<std::uint32_t>(params.paper_min_observations)) return;
  const double threshold = params.paper_displacement_threshold;
  const double moving_probability = normalCdf((estimate.displacement - threshold) / sum_sigma);
  const bool moving = estimate.displacement > threshold;
  estimate.state = moving ? ObstacleState::Moving : ObstacleState::Static;
  estimate.reason = StateReason::Displacement;
  estimate.confidence = static_cast<float>(moving ? moving_probability : 1.0 - moving_probability);
}

/// The rate-independent rule: MOVING faster than moving_speed (holdingSpeed once MOVING), by
/// significant displacements over min_observation_time, real ones where `real_support` needs them,
/// with the centroid moving too. `centroid_agrees`: the centroid's own velocity corroborates them.
void classifyRateIndependent(const MotionClassificationParams& params, const WindowMotion& window, double stamp,
                             double first_seen, double sum_sigma, bool was_moving, RealSupport real_support,
                             bool centroid_agrees, MotionEstimate& estimate) {
  if (!reaches(stamp - first_seen, params.min_observation_time)) return;
  const double duration = window.duration;
  const double speed = estimate.displacement / duration;
  const double speed_sigma = sum_sigma / duration;
  const double threshold = was_moving ? holdingSpeed(params) : params.moving_speed;
  const double real_fraction = static_cast<double>(window.real_samples) / static_cast<double>(window.count);
  // Significant points of a static object can slide along its outline (the ends of a wall seen
  // between table legs, the eccentric point of a pillar) while its centroid stays: the centroid
  // must move too.
  const bool supported = real_support == RealSupport::Never || real_fraction >= params.min_real_fraction ||
                         (was_moving && real_support == RealSupport::ToBecome);
  // A far leg's few significant points scatter by centimetres, its centroid less: where the
  // centroid's own velocity agrees, the displacements need a lower significance.
  double significance_needed = params.min_speed_significance;
  if (centroid_agrees) {
    significance_needed = std::min(significance_needed, params.corroborated_speed_significance);
    estimate.centroid_corroborated = true;
  }
  // Becoming MOVING takes displacements over min_observation_time: scans without one (the object
  // split or merged) do not count, nor do those before it was last seen intact (classify()).
  const bool observed_long_enough =
      was_moving || (reaches(duration, params.min_observation_time) && window.count >= kMinSamplesToBecomeMoving);
  const bool moving = speed > threshold && supported && observed_long_enough &&
                      window.centroid_speed > threshold &&
                      (was_moving || speed > significance_needed * speed_sigma);
  const double moving_probability = normalCdf((speed - threshold) / speed_sigma);
  estimate.state = moving ? ObstacleState::Moving : ObstacleState::Static;
  estimate.reason = StateReason::Displacement;
  estimate.confidence = static_cast<float>(moving ? moving_probability : 1.0 - moving_probability);
}

}  // namespace

MotionEstimate MotionHistory::classifySince(const MotionClassificationParams& params, double since,
                                            double stamp, const Eigen::Vector2d& position, double first_seen,
                                            std::uint32_t observations, ObstacleState previous,
                                            RealSupport real_support, bool centroid_corroborates) const {
  const bool paper_mode = params.mode == ClassificationMode::PaperFaithful;
  // (Its largest displacement is not needed.)
  const WindowMotion window = windowFrom<false>(firstAfter(since), position);
  if (window.count == 0 || window.duration <= 0.0) return unobserved();

  MotionEstimate estimate;
  const Eigen::Vector2d& sum = window.sum;
  const double duration = window.duration;
  estimate.displacement = sum.norm();

  // Velocity over the window; the covariance of the summed displacement from the residuals of the
  // samples about it and their lag-1 autocovariance, about a velocity trend where the track
  // speeds up (or, its centroid moving steadily, slows down) significantly. See docs/decisions/0012.
  const Eigen::Vector2d velocity = sum / duration;
  const bool was_moving = previous == ObstacleState::Moving;
  const CentroidAgreement centroid =
      centroid_corroborates && !paper_mode && !was_moving
          ? centroidAgreement(params, window, stamp, position)
          : CentroidAgreement::None;
  // (Eq. 16 as printed has no trend: a zero acceleration makes mean_time irrelevant.)
  const VelocityTrend trend = paper_mode ? VelocityTrend()
                                         : velocityTrend(window, params.min_speed_significance,
                                                         centroid == CentroidAgreement::Steady);
  const Eigen::Matrix2d sum_covariance = sumCovariance(window, velocity, trend, params.position_sigma);
  estimate.velocity = velocity;
  estimate.velocity_covariance = sum_covariance / (duration * duration);

  // Standard deviation of the summed displacement along its own direction.
  const Eigen::Vector2d direction = estimate.displacement > 0.0
                                        ? Eigen::Vector2d(sum / estimate.displacement)
                                        : Eigen::Vector2d(1.0, 0.0);
  const double sum_sigma = std::sqrt(std::max(direction.dot(sum_covariance * direction), 1e-12));
  if (paper_mode) {
    classifyAsPrinted(params, observations, sum_sigma, estimate);
  } else {
    classifyRateIndependent(params, window, stamp, first_seen, sum_sigma, was_moving, real_support,
                            centroid != CentroidAgreement::None, estimate);
  }
  return estimate;
}

}  // namespace laser_moving_obstacles
