#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/wheel_drift.h"

namespace laser_moving_obstacles {

/// How the last pose was obtained.
enum class OdometryStatus : std::uint8_t {
  First,              ///< first scan since construction or reset: the pose is the origin
  Ok,                 ///< ICP accepted
  Degenerate,         ///< ICP accepted across the scene, the prior taken along a featureless direction
  TooFewPoints,       ///< fell back to the prior: not enough points in the scan or the key scan
  LowGoodness,        ///< fell back: too few of the scan's points found a correspondence
  NoResult,           ///< fell back: ICP returned no Gaussian estimate
  /// fell back: ICP departs from the wheels beyond max_prior_difference_*, unconfirmed by a second
  PriorDisagreement,
  TooFast,            ///< fell back: ICP implies a speed the robot cannot have
  /// fell back: without wheels, ICP departs from the constant-velocity guess beyond max_acceleration
  TooAbrupt,
};

/// A short English description of a status, for diagnostics.
const char* describe(OdometryStatus status);

/// Whether the pose came from the prior instead of ICP.
inline bool isFallback(OdometryStatus status) {
  return status != OdometryStatus::First && status != OdometryStatus::Ok &&
         status != OdometryStatus::Degenerate;
}

struct LaserOdometryParams {
  // MRPT CICP (point-to-point); defaults from the figure-eight recording (docs/decisions/0020).
  unsigned max_iterations = 100;             ///< CICP maxIterations (not a hard cap in MRPT)
  double initial_match_distance = 0.75;      ///< m, CICP thresholdDist
  double initial_match_angle = 0.15 * M_PI / 180.0;  ///< rad, CICP thresholdAng
  double threshold_decay = 0.5;              ///< CICP ALFA
  double final_match_distance = 0.03;        ///< m, CICP smallestThresholdDist
  unsigned decimation = 1;                   ///< CICP corresponding_points_decimation, at least
  /// The decimation grows so that at most this many points look for a correspondence (0: all).
  std::size_t max_icp_points = 250;

  /// Point-to-line refinement after MRPT's: Gauss-Newton iterations (0: off, docs/decisions/0004)
  /// and match distance (m).
  int point_to_line_iterations = 0;
  double point_to_line_match_distance = 0.3;

  // Matching against one key scan until the sensor moved this far removes the scan-to-scan bias.
  bool use_key_scan = true;
  double key_scan_distance = 0.1;             ///< m
  double key_scan_angle = 10.0 * M_PI / 180.0;  ///< rad

  // Checks; a failed check falls back to the prior motion.
  std::size_t min_points = 20;
  double min_goodness = 0.3;                  ///< fraction of points with a correspondence
  /// m and rad per scan: ICP departing farther from the wheels needs a second alignment to agree.
  double max_prior_difference_distance = 0.2;
  double max_prior_difference_angle = 0.1;
  double max_speed = 3.0;                     ///< m/s
  double max_yaw_rate = 3.0;                  ///< rad/s
  /// m/s^2 and rad/s^2: without wheels, the constant-velocity guess errs by this x dt^2 + 3 sigmas.
  double max_acceleration = 5.0;
  double max_angular_acceleration = 10.0;
  /// Eigenvalue ratio of the key scan's normals below which the prior fills the weak direction.
  double min_constraint_ratio = 0.03;
  double normal_span = 0.1;                   ///< m, a normal is taken over points this far apart
  double normal_neighbour_distance = 0.2;     ///< m, across a wider gap between beams, no normal

  // Covariance of the prior motion, per scan: sigma = base + per unit of motion.
  double prior_sigma_xy = 0.01;               ///< m
  double prior_sigma_xy_per_metre = 0.1;
  double prior_sigma_yaw = 0.005;             ///< rad
  double prior_sigma_yaw_per_radian = 0.1;
  /// The constant-velocity guess is this many times less certain than wheel odometry.
  double constant_velocity_inflation = 5.0;
  double min_icp_sigma_xy = 0.002;            ///< m, floor of ICP's per-scan covariance
  double min_icp_sigma_yaw = 0.001;           ///< rad
};

/// The odometry of one scan.
struct OdometryEstimate {
  Pose2 pose;                 ///< sensor in the odometry frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of pose (x, y, yaw), grows with travel
  Pose2 motion;               ///< since the previous scan, in the previous sensor frame
  Eigen::Matrix3d motion_covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< m/s, m/s, rad/s in the sensor frame
  OdometryStatus status = OdometryStatus::First;
  double goodness = 0.0;      ///< ICP fraction of matched points, 0..1
  unsigned iterations = 0;    ///< ICP iterations
  /// False when ICP stopped at max_iterations: its result is still checked and may be used.
  bool converged = true;
  double constraint_ratio = 0.0;  ///< of the key scan, see min_constraint_ratio
  bool key_scan_renewed = false;
  std::size_t points = 0;     ///< points of the scan used
  /// The prior given was not finite or beyond twice max_speed or max_yaw_rate: not used.
  bool prior_refused = false;
  /// The covariance could not be propagated (it overflowed): it restarted at kUnknownVariance.
  bool covariance_reset = false;
  /// ICP departed from the wheels beyond max_prior_difference_*, was confirmed and used: they slipped.
  bool prior_overruled = false;
  /// The wheel odometry's drift, measured on the scans where ICP was used.
  WheelDriftEstimate wheel_drift;
};

/// m^2 and rad^2: the variance reported for a pose whose uncertainty could not be computed.
constexpr double kUnknownVariance = 1e6;

/// Laser odometry with MRPT's CICP against a key scan, from a wheel or constant-velocity prior; a
/// failed match falls back to the prior and says why (OdometryEstimate::status).
class LaserOdometry {
 public:
  explicit LaserOdometry(const LaserOdometryParams& params = LaserOdometryParams());
  ~LaserOdometry();
  LaserOdometry(const LaserOdometry&) = delete;
  LaserOdometry& operator=(const LaserOdometry&) = delete;

  const LaserOdometryParams& params() const { return params_; }
  void setParams(const LaserOdometryParams& params);

  /// One scan: `points` in the sensor frame (non-finite ones skipped), `stamp` in s (increasing),
  /// `prior_motion` the wheels' motion since the previous scan, in the previous sensor frame.
  const OdometryEstimate& update(const Point2* points, std::size_t count, double stamp,
                                 const std::optional<Pose2>& prior_motion = std::nullopt);
  template <class Container>
  const OdometryEstimate& update(const Container& points, double stamp,
                                 const std::optional<Pose2>& prior_motion = std::nullopt) {
    return update(points.data(), points.size(), stamp, prior_motion);
  }

  const OdometryEstimate& estimate() const { return estimate_; }
  /// Forgets the key scan and the velocity; the next scan starts again at the origin.
  void reset();

 private:
  struct Matcher;
  /// One ICP alignment against the key scan: Ok with `pose` and `covariance` in odom axes, or why not.
  struct Alignment {
    OdometryStatus status = OdometryStatus::NoResult;
    Pose2 pose;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    double goodness = 0.0;
    unsigned iterations = 0;
  };
  /// Two alignments are the same pose within this many final_match_distance and this angle (rad).
  static constexpr double kSameAlignmentFactor = 2.0;
  static constexpr double kSameAlignmentAngle = 0.02;
  /// m: a rotation of final_match_distance / this moves points this far away by final_match_distance.
  static constexpr double kTypicalRange = 3.0;
  /// The refinement moves MRPT's alignment by at most this many final_match_distance.
  static constexpr double kMaxRefinementFactor = 2.0;
  /// An alignment matching this larger a fraction of the scan than the other wins over it.
  static constexpr double kClearlyBetterGoodness = 0.1;

  /// What a scan is aligned from: the previous pose and the prior motion since it.
  struct ScanPrior {
    double dt = 0.0;          ///< s since the previous scan
    bool from_wheels = false;  ///< the prior is the wheels' motion, not the constant-velocity guess
    Pose2 motion;             ///< in the previous sensor frame
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    Pose2 previous_pose;      ///< odometry frame
    Eigen::Matrix3d previous_covariance = Eigen::Matrix3d::Zero();
    Pose2 guess;              ///< previous_pose * motion
  };
  /// The first scan (or the first since reset()): the origin, and the key scan.
  void startAtOrigin(const Point2* points, std::size_t count, std::size_t usable, double stamp);
  /// The prior of the scan at `stamp`, from the wheels' `prior_motion` when plausible.
  ScanPrior priorAt(double stamp, const std::optional<Pose2>& prior_motion);
  /// ICP from the prior's guess, checked against the wheels by a second opinion (`status`).
  Alignment alignWithKey(const ScanPrior& prior, std::size_t usable, std::size_t key_points, OdometryStatus& status);
  /// Takes an Ok alignment as `motion` unless too fast or abrupt; the prior along a free direction.
  void acceptAlignment(Alignment& icp, const ScanPrior& prior, OdometryStatus& status, Pose2& motion,
                       Eigen::Matrix3d& motion_covariance) const;
  /// The pose and its covariance after `motion` from the previous pose.
  void moveBy(const ScanPrior& prior, const Pose2& motion, const Eigen::Matrix3d& motion_covariance);
  /// Makes the scan the key scan when the sensor has moved enough from it, or after a fallback.
  void renewKeyScan(const Point2* points, std::size_t count, std::size_t usable, bool fallback);
  Eigen::Matrix3d priorCovariance(const Pose2& motion, bool from_wheels) const;
  /// Whether a prior motion over `dt` seconds is finite and within what the robot can do.
  bool plausiblePrior(const Pose2& motion, double dt) const;
  /// ICP against the key scan from `relative_guess` (the current scan in the key scan's frame).
  Alignment align(const Pose2& relative_guess, std::size_t usable);
  /// MRPT's alignment `relative` (in the key scan's frame) refined point-to-line, every `stride`-th point.
  Pose2 refined(const Pose2& relative, std::size_t stride);
  /// Whether a motion differs from the wheels' (`difference`: wheels to it) beyond their gate.
  bool beyondPriorGate(const Pose2& difference) const;
  /// The motion over `dt` at the last measured velocity (none when it is not known).
  Pose2 constantVelocityMotion(double dt) const;
  /// The alignment to use when ICP from the wheels' guess (`first`) departed beyond their gate and
  /// `second` started from the constant-velocity guess; `status` Ok or PriorDisagreement.
  Alignment secondOpinion(const Alignment& first, const Alignment& second, OdometryStatus& status) const;
  /// Whether `difference` (guess to ICP) from the constant-velocity guess is beyond what the
  /// acceleration limits explain over `dt` s.
  bool tooAbrupt(const Pose2& difference, const Eigen::Matrix3d& prior_covariance, double dt) const;

  LaserOdometryParams params_;
  std::unique_ptr<Matcher> matcher_;
  OdometryEstimate estimate_;
  bool initialized_ = false;
  /// Whether estimate_.velocity was measured (not right after a match rejected as too abrupt).
  bool velocity_known_ = false;
  double last_stamp_ = 0.0;
  Pose2 key_pose_;  ///< pose of the key scan in the odometry frame
  WheelDrift wheel_drift_;
};

}  // namespace laser_moving_obstacles
