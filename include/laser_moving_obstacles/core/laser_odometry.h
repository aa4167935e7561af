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
  /// fell back: ICP differs from the wheel odometry beyond max_prior_difference_*, and a second
  /// alignment from the constant-velocity guess did not confirm it
  PriorDisagreement,
  TooFast,            ///< fell back: ICP implies a speed the robot cannot have
  /// fell back: without wheel odometry, ICP departs from the constant-velocity guess by more than
  /// the robot can accelerate (a match that slid along a corridor); the next scan is believed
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
  // MRPT CICP (classic point-to-point). Defaults tuned on the real figure-eight recording
  // (design.md): wide capture, fine final threshold; at most 250 query points, which there gives
  // an ATE of 0.13 m (0.15 m with all 361) at 0.9 ms per scan.
  unsigned max_iterations = 100;             ///< CICP maxIterations (not a hard cap in MRPT)
  double initial_match_distance = 0.75;      ///< m, CICP thresholdDist
  double initial_match_angle = 0.15 * M_PI / 180.0;  ///< rad, CICP thresholdAng
  double threshold_decay = 0.5;              ///< CICP ALFA
  double final_match_distance = 0.03;        ///< m, CICP smallestThresholdDist
  unsigned decimation = 1;                   ///< CICP corresponding_points_decimation, at least
  /// The decimation grows so that at most this many points of a scan look for a correspondence:
  /// every second beam of a 361-beam SICK, every fifth of a 1081-beam UTM-30LX (0 disables).
  std::size_t max_icp_points = 250;

  /// Point-to-line refinement after MRPT's alignment: at most this many Gauss-Newton iterations
  /// (0 disables), query points matched to reference points at most this far (m).
  int point_to_line_iterations = 0;
  double point_to_line_match_distance = 0.3;

  // Key scan: matching against one reference scan until the sensor has moved this far removes
  // the scan-to-scan bias of point-to-point ICP at high scan rates.
  bool use_key_scan = true;
  double key_scan_distance = 0.1;             ///< m
  double key_scan_angle = 10.0 * M_PI / 180.0;  ///< rad

  // Checks; a failed check falls back to the prior motion.
  std::size_t min_points = 20;
  double min_goodness = 0.3;                  ///< fraction of points with a correspondence
  /// m and rad per scan: ICP departing farther from the wheel odometry is checked by a second
  /// alignment from the constant-velocity guess; the wheels are kept when it does not confirm ICP.
  double max_prior_difference_distance = 0.2;
  double max_prior_difference_angle = 0.1;
  double max_speed = 3.0;                     ///< m/s
  double max_yaw_rate = 3.0;                  ///< rad/s
  /// m/s^2 and rad/s^2: without wheel odometry, the constant-velocity guess is off by at most
  /// this times the squared scan interval, plus 3 of its sigmas.
  double max_acceleration = 5.0;
  double max_angular_acceleration = 10.0;
  /// Smallest eigenvalue over the largest of the key scan's normal-direction matrix below which
  /// the scene constrains one direction too weakly (a corridor): the prior is used along it.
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
  /// The prior motion given was not finite or faster than the robot can move (twice max_speed or
  /// max_yaw_rate): the constant-velocity guess was used instead.
  bool prior_refused = false;
  /// The covariance could not be propagated (it overflowed): it restarted at kUnknownVariance.
  bool covariance_reset = false;
  /// ICP departed from the wheel odometry beyond max_prior_difference_*, a second alignment
  /// confirmed it, and it was used: the wheels slipped.
  bool prior_overruled = false;
  /// The wheel odometry's drift, measured on the scans where ICP was used.
  WheelDriftEstimate wheel_drift;
};

/// m^2 and rad^2: the variance reported for a pose whose uncertainty could not be computed.
constexpr double kUnknownVariance = 1e6;

/// Laser odometry with MRPT's CICP, against a key scan or the previous scan, with a prior from
/// wheel odometry or a constant-velocity guess. A failed match never makes the pose jump: it
/// falls back to the prior, inflates the covariance and says why (OdometryEstimate::status).
class LaserOdometry {
 public:
  explicit LaserOdometry(const LaserOdometryParams& params = LaserOdometryParams());
  ~LaserOdometry();
  LaserOdometry(const LaserOdometry&) = delete;
  LaserOdometry& operator=(const LaserOdometry&) = delete;

  const LaserOdometryParams& params() const { return params_; }
  void setParams(const LaserOdometryParams& params);

  /// One scan: `points` in the sensor frame (non-finite entries are skipped), `stamp` in s.
  /// `prior_motion`: the sensor's motion since the previous scan (in the previous sensor frame)
  /// from wheel odometry, when known. Stamps must increase; call reset() otherwise.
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
  /// One ICP alignment against the key scan: Ok with `pose` and `covariance` in odom axes, or
  /// the status that says why it cannot be used.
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

  Eigen::Matrix3d priorCovariance(const Pose2& motion, bool from_wheels) const;
  /// Whether a prior motion over `dt` seconds is finite and within what the robot can do.
  bool plausiblePrior(const Pose2& motion, double dt) const;
  /// ICP against the key scan from `relative_guess` (the current scan in the key scan's frame).
  Alignment align(const Pose2& relative_guess, std::size_t usable);
  /// MRPT's alignment `relative` (current scan in the key scan's frame) refined point-to-line,
  /// with every `stride`-th point.
  Pose2 refined(const Pose2& relative, std::size_t stride);
  /// Whether a motion differs from the wheels' (`difference`: wheels to it) beyond their gate.
  bool beyondPriorGate(const Pose2& difference) const;
  /// The motion over `dt` at the last measured velocity (none when it is not known).
  Pose2 constantVelocityMotion(double dt) const;
  /// ICP from the wheels' guess (`first`) departed beyond their gate; `second` started from the
  /// constant-velocity guess. The alignment to use, with status Ok, or PriorDisagreement.
  Alignment secondOpinion(const Alignment& first, const Alignment& second, OdometryStatus& status) const;
  /// Whether ICP's motion departs from the constant-velocity guess (of covariance
  /// `prior_covariance`) by `difference` (guess to ICP) more than an acceleration within the
  /// limits explains over `dt` seconds.
  bool tooAbrupt(const Pose2& difference, const Eigen::Matrix3d& prior_covariance, double dt) const;

  LaserOdometryParams params_;
  std::unique_ptr<Matcher> matcher_;
  OdometryEstimate estimate_;
  bool initialized_ = false;
  /// Whether estimate_.velocity was measured: not before the first match, nor right after a
  /// match was rejected as too abrupt (two in a row are believed).
  bool velocity_known_ = false;
  double last_stamp_ = 0.0;
  Pose2 key_pose_;  ///< pose of the key scan in the odometry frame
  WheelDrift wheel_drift_;
};

}  // namespace laser_moving_obstacles
