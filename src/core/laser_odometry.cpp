#include "laser_moving_obstacles/core/laser_odometry.h"

#include "laser_moving_obstacles/core/point_to_line_refinement.h"

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/slam/CICP.h>
#include <mrpt/version.h>

#include <algorithm>
#include <cassert>
#include <cmath>

// The CICP, CSimplePointsMap and CPosePDFGaussian calls used here are the same from MRPT 2.0
// (Debian 12 has 2.5, Debian 13 2.14); MRPT 1.x passed the alignment result by pointer.
#if MRPT_VERSION < 0x200
#error "laser_moving_obstacles needs MRPT 2.0 or newer"
#endif

namespace laser_moving_obstacles {

namespace {

/// How strongly a scan's surfaces constrain each direction of translation: the sum of n n^T over
/// the normals n of its points (point-to-line ICP's translational information matrix).
struct TranslationConstraint {
  double ratio = 0.0;                                    ///< smallest / largest eigenvalue
  Eigen::Vector2d weak_direction = Eigen::Vector2d::UnitX();  ///< unit, eigenvector of the smallest
};

TranslationConstraint translationConstraint(const std::vector<SurfacePoint>& surface) {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (const SurfacePoint& point : surface) {
    if (!point.has_normal) continue;
    const Eigen::Vector2d normal = point.normal.cast<double>();
    information += normal * normal.transpose();
  }
  // Eigen decomposition of the symmetric 2x2 matrix [[a, b], [b, c]] in closed form.
  const double a = information(0, 0), b = information(0, 1), c = information(1, 1);
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  const double smallest = mean - radius, largest = mean + radius;
  TranslationConstraint constraint;
  if (largest > 0.0) constraint.ratio = std::max(0.0, smallest) / largest;
  Eigen::Vector2d weak = std::fabs(b) > 1e-12 * largest
                             ? Eigen::Vector2d(smallest - c, b)
                             : (a <= c ? Eigen::Vector2d::UnitX() : Eigen::Vector2d::UnitY());
  constraint.weak_direction = weak.normalized();
  return constraint;
}

/// Jacobians of pose = a * b with respect to a and to b.
void compositionJacobians(const Pose2& a, const Pose2& b, Eigen::Matrix3d& wrt_a,
                          Eigen::Matrix3d& wrt_b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  wrt_a << 1.0, 0.0, -s * b.x - c * b.y, 0.0, 1.0, c * b.x - s * b.y, 0.0, 0.0, 1.0;
  wrt_b << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
}

/// The covariance of a motion expressed in a frame rotated by `yaw` relative to where it was given.
Eigen::Matrix3d rotateCovariance(const Eigen::Matrix3d& covariance, double yaw) {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return rotation * covariance * rotation.transpose();
}

}  // namespace

const char* describe(OdometryStatus status) {
  switch (status) {
    case OdometryStatus::First: return "first scan";
    case OdometryStatus::Ok: return "ok";
    case OdometryStatus::Degenerate: return "degenerate scene, prior used along its free direction";
    case OdometryStatus::TooFewPoints: return "too few points, prior used";
    case OdometryStatus::LowGoodness: return "low ICP goodness, prior used";
    case OdometryStatus::NoResult: return "ICP gave no Gaussian result, prior used";
    case OdometryStatus::PriorDisagreement: return "ICP disagrees with wheel odometry, prior used";
    case OdometryStatus::TooFast: return "ICP motion implausibly fast, prior used";
    case OdometryStatus::TooAbrupt: return "ICP motion implausibly abrupt, prior used";
  }
  return "unknown";
}

struct LaserOdometry::Matcher {
  mrpt::slam::CICP icp;
  mrpt::maps::CSimplePointsMap maps[2];
  int key = 0;  ///< index of the key scan's map; the other holds the current scan
  TranslationConstraint key_constraint;
  std::vector<SurfacePoint> key_surface;  ///< the key map's points, in its order, with their normals
  std::vector<Point2> current_points;     ///< the current map's points, for the refinement only
  PointToLineRefinement refinement;
  std::vector<std::uint8_t> used;  ///< per input point: finite

  mrpt::maps::CSimplePointsMap& keyMap() { return maps[key]; }
  mrpt::maps::CSimplePointsMap& currentMap() { return maps[1 - key]; }

  void configure(const LaserOdometryParams& params) {
    icp.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    auto& options = icp.options;
    options.ICP_algorithm = mrpt::slam::icpClassic;
    options.ICP_covariance_method = mrpt::slam::icpCovLinealMSE;
    options.maxIterations = params.max_iterations;
    options.thresholdDist = params.initial_match_distance;
    options.thresholdAng = params.initial_match_angle;
    options.ALFA = params.threshold_decay;
    options.smallestThresholdDist = params.final_match_distance;
    options.corresponding_points_decimation = std::max(1u, params.decimation);
    options.skip_quality_calculation = true;
    options.onlyUniqueRobust = false;
    options.doRANSAC = false;
  }

  /// Loads the usable (finite) points into the current map without freeing its memory, and into
  /// current_points when `keep_points` (the refinement's query points).
  std::size_t load(const Point2* points, std::size_t count, bool keep_points) {
    used.assign(count, 0);
    std::size_t usable = 0;
    constexpr float kMaxSquaredRange = kMaxPhysicalRange * kMaxPhysicalRange;
    for (std::size_t i = 0; i < count; ++i) {
      // Finite, and within the physical range: MRPT's matching overflows on astronomic points.
      used[i] = points[i].allFinite() && points[i].squaredNorm() <= kMaxSquaredRange;
      usable += used[i];
    }
    mrpt::maps::CSimplePointsMap& map = currentMap();
    map.resize(usable);
    current_points.clear();
    std::size_t k = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (!used[i]) continue;
      map.setPointFast(k++, points[i].x(), points[i].y(), 0.f);
      if (keep_points) current_points.push_back(points[i]);
    }
    map.mark_as_modified();
    return usable;
  }

  void makeCurrentTheKey(const Point2* points, std::size_t count, const LaserOdometryParams& params) {
    surfacePoints(points, count, used, params.normal_span, params.normal_neighbour_distance, key_surface);
    key_constraint = translationConstraint(key_surface);
    key = 1 - key;
  }
};

LaserOdometry::LaserOdometry(const LaserOdometryParams& params)
    : params_(params), matcher_(new Matcher) {
  matcher_->configure(params_);
}

LaserOdometry::~LaserOdometry() = default;

void LaserOdometry::setParams(const LaserOdometryParams& params) {
  params_ = params;
  matcher_->configure(params_);
}

void LaserOdometry::reset() {
  initialized_ = false;
  velocity_known_ = false;
  estimate_ = OdometryEstimate();
  key_pose_ = Pose2();
  wheel_drift_.reset();
}

Eigen::Matrix3d LaserOdometry::priorCovariance(const Pose2& motion, bool from_wheels) const {
  const double inflation = from_wheels ? 1.0 : params_.constant_velocity_inflation;
  const double sigma_xy =
      inflation * (params_.prior_sigma_xy + params_.prior_sigma_xy_per_metre * motion.distance());
  const double sigma_yaw =
      inflation * (params_.prior_sigma_yaw + params_.prior_sigma_yaw_per_radian * std::fabs(motion.yaw));
  return Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_yaw * sigma_yaw).asDiagonal();
}

bool LaserOdometry::tooAbrupt(const Pose2& difference, const Eigen::Matrix3d& prior_covariance, double dt) const {
  // Beyond the guess's own uncertainty (3 sigmas: it moves on at a velocity measured from noisy
  // matches), only an acceleration explains the difference.
  const double sigma_xy = std::sqrt(prior_covariance(0, 0));
  const double sigma_yaw = std::sqrt(prior_covariance(2, 2));
  return difference.distance() > params_.max_acceleration * dt * dt + 3.0 * sigma_xy ||
         std::fabs(difference.yaw) > params_.max_angular_acceleration * dt * dt + 3.0 * sigma_yaw;
}

bool LaserOdometry::plausiblePrior(const Pose2& motion, double dt) const {
  // Wheel odometry may run somewhat faster than max_speed (a tight setting, stamp jitter): only
  // a prior beyond twice the limits, and never a non-finite one, is corrupt data.
  constexpr double kTolerance = 2.0;
  if (!std::isfinite(motion.x) || !std::isfinite(motion.y) || !std::isfinite(motion.yaw)) return false;
  return motion.distance() <= kTolerance * params_.max_speed * dt + 3.0 * params_.prior_sigma_xy &&
         std::fabs(motion.yaw) <= kTolerance * params_.max_yaw_rate * dt + 3.0 * params_.prior_sigma_yaw;
}

LaserOdometry::Alignment LaserOdometry::align(const Pose2& relative_guess, std::size_t usable) {
  Matcher& matcher = *matcher_;
  std::size_t decimation = std::max<std::size_t>(1, params_.decimation);
  if (params_.max_icp_points > 0)
    decimation = std::max(decimation, (usable + params_.max_icp_points - 1) / params_.max_icp_points);
  matcher.icp.options.corresponding_points_decimation = static_cast<std::uint32_t>(decimation);
  mrpt::slam::CICP::TReturnInfo info;
  const mrpt::poses::CPosePDF::Ptr result = matcher.icp.Align(
      &matcher.keyMap(), &matcher.currentMap(),
      mrpt::poses::CPose2D(relative_guess.x, relative_guess.y, relative_guess.yaw), info);
  Alignment alignment;
  alignment.goodness = info.goodness;
  alignment.iterations = info.nIterations;
  const auto* gaussian = dynamic_cast<const mrpt::poses::CPosePDFGaussian*>(result.get());
  if (!gaussian) return alignment;  // NoResult
  const Pose2 relative(gaussian->mean.x(), gaussian->mean.y(), gaussian->mean.phi());
  Eigen::Matrix3d& covariance = alignment.covariance;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) covariance(r, c) = gaussian->cov(r, c);
  // Degenerate points (all at one place) leave MRPT's covariance NaN.
  if (!std::isfinite(relative.x) || !std::isfinite(relative.y) || !std::isfinite(relative.yaw) ||
      !covariance.allFinite())
    return alignment;  // NoResult
  if (alignment.goodness < params_.min_goodness) {
    alignment.status = OdometryStatus::LowGoodness;
    return alignment;
  }
  alignment.pose = key_pose_ * refined(relative, decimation);
  covariance = rotateCovariance(covariance, key_pose_.yaw);  // key frame -> odom axes
  const double floor_xy = params_.min_icp_sigma_xy * params_.min_icp_sigma_xy;
  const double floor_yaw = params_.min_icp_sigma_yaw * params_.min_icp_sigma_yaw;
  covariance += Eigen::Vector3d(floor_xy, floor_xy, floor_yaw).asDiagonal();
  alignment.status = OdometryStatus::Ok;
  return alignment;
}

// The second stage: point-to-line from MRPT's point-to-point alignment, kept when it converges
// near it (a refinement, not a new search).
Pose2 LaserOdometry::refined(const Pose2& relative, std::size_t stride) {
  if (params_.point_to_line_iterations <= 0) return relative;
  Matcher& matcher = *matcher_;
  const mrpt::maps::CSimplePointsMap& key_map = matcher.keyMap();
  PointToLineRefinement::Params refinement;
  refinement.max_iterations = params_.point_to_line_iterations;
  refinement.max_match_distance = params_.point_to_line_match_distance;
  // MRPT's alignment is off by a fraction of its final match distance.
  refinement.start_sigma_xy = params_.final_match_distance;
  refinement.start_sigma_yaw = params_.final_match_distance / kTypicalRange;
  const PointToLineRefinement::Result result = matcher.refinement.refine(
      relative, matcher.current_points.data(), matcher.current_points.size(), stride, matcher.key_surface,
      refinement, [&key_map](float x, float y, float& squared_distance) {
        return key_map.kdTreeClosestPoint2D(x, y, squared_distance);
      });
  if (!result.refined) return relative;
  // MRPT's bias is a fraction of the beam spacing: a larger correction is another solution.
  const Pose2 change = relative.inverse() * result.pose;
  if (change.distance() > kMaxRefinementFactor * params_.final_match_distance) return relative;
  return result.pose;
}

bool LaserOdometry::beyondPriorGate(const Pose2& difference) const {
  return difference.distance() > params_.max_prior_difference_distance ||
         std::fabs(difference.yaw) > params_.max_prior_difference_angle;
}

Pose2 LaserOdometry::constantVelocityMotion(double dt) const {
  if (!velocity_known_) return Pose2();
  const Eigen::Vector3d& velocity = estimate_.velocity;
  return Pose2(velocity.x() * dt, velocity.y() * dt, velocity.z() * dt);
}

// ICP from the wheels' guess (`first`) is beyond their gate. When ICP from a second start lands on
// the same pose, the match does not depend on where it started: the scans, not the wheels, are
// right. When the two land apart, the one that matches clearly more of the scan wins; when
// neither does, nothing tells which to believe and the wheels are kept.
LaserOdometry::Alignment LaserOdometry::secondOpinion(const Alignment& first, const Alignment& second,
                                                      OdometryStatus& status) const {
  status = OdometryStatus::Ok;
  if (second.status != OdometryStatus::Ok) {
    status = OdometryStatus::PriorDisagreement;
    return first;
  }
  const Pose2 apart = first.pose.inverse() * second.pose;
  const bool same = apart.distance() <= kSameAlignmentFactor * params_.final_match_distance &&
                    std::fabs(apart.yaw) <= kSameAlignmentAngle;
  if (same) return first;
  if (second.goodness >= first.goodness + kClearlyBetterGoodness) return second;
  if (first.goodness >= second.goodness + kClearlyBetterGoodness) return first;
  status = OdometryStatus::PriorDisagreement;
  return first;
}

void LaserOdometry::startAtOrigin(const Point2* points, std::size_t count, std::size_t usable, double stamp) {
  estimate_ = OdometryEstimate();
  estimate_.points = usable;
  estimate_.key_scan_renewed = true;
  matcher_->makeCurrentTheKey(points, count, params_);
  estimate_.constraint_ratio = matcher_->key_constraint.ratio;
  key_pose_ = Pose2();
  initialized_ = true;
  last_stamp_ = stamp;
}

LaserOdometry::ScanPrior LaserOdometry::priorAt(double stamp, const std::optional<Pose2>& prior_motion) {
  ScanPrior prior;
  prior.dt = std::max(stamp - last_stamp_, 1e-6);
  const double dt = prior.dt;
  last_stamp_ = stamp;
  estimate_.prior_refused = prior_motion && !plausiblePrior(*prior_motion, dt);
  prior.from_wheels = prior_motion && !estimate_.prior_refused;
  const Eigen::Vector3d& velocity = estimate_.velocity;
  prior.motion = prior.from_wheels ? *prior_motion
                                   : Pose2(velocity.x() * dt, velocity.y() * dt, velocity.z() * dt);
  prior.covariance = priorCovariance(prior.motion, prior.from_wheels);
  prior.previous_pose = estimate_.pose;
  prior.previous_covariance = estimate_.covariance;
  prior.guess = prior.previous_pose * prior.motion;
  return prior;
}

LaserOdometry::Alignment LaserOdometry::alignWithKey(const ScanPrior& prior, std::size_t usable,
                                                     std::size_t key_points, OdometryStatus& status) {
  Alignment icp;
  if (usable < params_.min_points || key_points < params_.min_points) {
    status = OdometryStatus::TooFewPoints;
    return icp;
  }
  const Pose2& previous_pose = prior.previous_pose;
  icp = align(key_pose_.inverse() * prior.guess, usable);
  status = icp.status;
  if (status == OdometryStatus::Ok && prior.from_wheels &&
      beyondPriorGate(prior.motion.inverse() * (previous_pose.inverse() * icp.pose))) {
    // The wheels are a prior, not a referee. When the constant-velocity guess, the other prior,
    // disagrees with them too, ICP from it tells which of the two is wrong; when both priors
    // agree against ICP, ICP is what went wrong.
    const Pose2 constant_velocity = constantVelocityMotion(prior.dt);
    if (beyondPriorGate(prior.motion.inverse() * constant_velocity)) {
      const Alignment second = align(key_pose_.inverse() * (previous_pose * constant_velocity), usable);
      icp = secondOpinion(icp, second, status);
      estimate_.prior_overruled = status == OdometryStatus::Ok;
    } else {
      status = OdometryStatus::PriorDisagreement;
    }
  }
  estimate_.converged = icp.iterations < params_.max_iterations;
  return icp;
}

void LaserOdometry::acceptAlignment(Alignment& icp, const ScanPrior& prior, OdometryStatus& status, Pose2& motion,
                                    Eigen::Matrix3d& motion_covariance) const {
  const Pose2& previous_pose = prior.previous_pose;
  const double dt = prior.dt;
  const Matcher& matcher = *matcher_;
  if (matcher.key_constraint.ratio < params_.min_constraint_ratio) {
    // Along the free direction (in odom axes) ICP only follows its initial guess: use the prior.
    const Eigen::Vector2d weak = key_pose_.rotate(matcher.key_constraint.weak_direction);
    const Eigen::Vector2d icp_xy(icp.pose.x, icp.pose.y), guess_xy(prior.guess.x, prior.guess.y);
    const Eigen::Vector2d corrected = icp_xy + weak * weak.dot(guess_xy - icp_xy);
    icp.pose.x = corrected.x();
    icp.pose.y = corrected.y();
    const Eigen::Matrix3d prior_in_odom = rotateCovariance(prior.covariance, previous_pose.yaw);
    const double along = weak.dot(prior_in_odom.topLeftCorner<2, 2>() * weak);
    icp.covariance.topLeftCorner<2, 2>() += along * weak * weak.transpose();
    status = OdometryStatus::Degenerate;
  }
  const Pose2 icp_motion = previous_pose.inverse() * icp.pose;
  const Pose2 difference = prior.motion.inverse() * icp_motion;
  if (icp_motion.distance() / dt > params_.max_speed || std::fabs(icp_motion.yaw) / dt > params_.max_yaw_rate) {
    status = OdometryStatus::TooFast;
  } else if (!prior.from_wheels && velocity_known_ && tooAbrupt(difference, prior.covariance, dt)) {
    status = OdometryStatus::TooAbrupt;
  } else {
    motion = icp_motion;
    motion_covariance = rotateCovariance(icp.covariance, -previous_pose.yaw);  // previous frame
  }
}

void LaserOdometry::moveBy(const ScanPrior& prior, const Pose2& motion, const Eigen::Matrix3d& motion_covariance) {
  const Pose2& previous_pose = prior.previous_pose;
  Eigen::Matrix3d wrt_previous, wrt_motion;
  compositionJacobians(previous_pose, motion, wrt_previous, wrt_motion);
  estimate_.pose = previous_pose * motion;
  estimate_.covariance = wrt_previous * prior.previous_covariance * wrt_previous.transpose() +
                         wrt_motion * motion_covariance * wrt_motion.transpose();
  estimate_.covariance_reset = !estimate_.covariance.allFinite();
  if (estimate_.covariance_reset) estimate_.covariance = Eigen::Matrix3d::Identity() * kUnknownVariance;
  assert(std::isfinite(estimate_.pose.x) && std::isfinite(estimate_.pose.y) && std::isfinite(estimate_.pose.yaw));
  estimate_.motion = motion;
  estimate_.motion_covariance = motion_covariance;
}

void LaserOdometry::renewKeyScan(const Point2* points, std::size_t count, std::size_t usable, bool fallback) {
  // A new key scan after enough motion, after a fallback (the old key may not overlap), or every
  // scan in scan-to-scan mode.
  const Pose2 from_key = key_pose_.inverse() * estimate_.pose;
  estimate_.key_scan_renewed = !params_.use_key_scan || fallback ||
                               from_key.distance() > params_.key_scan_distance ||
                               std::fabs(from_key.yaw) > params_.key_scan_angle;
  if (estimate_.key_scan_renewed && usable >= params_.min_points) {
    matcher_->makeCurrentTheKey(points, count, params_);
    key_pose_ = estimate_.pose;
  } else {
    estimate_.key_scan_renewed = false;
  }
  estimate_.constraint_ratio = matcher_->key_constraint.ratio;
}

const OdometryEstimate& LaserOdometry::update(const Point2* points, std::size_t count, double stamp,
                                              const std::optional<Pose2>& prior_motion) {
  assert(std::isfinite(stamp));
  assert(points != nullptr || count == 0);
  Matcher& matcher = *matcher_;
  const std::size_t usable = matcher.load(points, count, params_.point_to_line_iterations > 0);
  const std::size_t key_points = matcher.keyMap().size();
  if (!initialized_) {
    startAtOrigin(points, count, usable, stamp);
    return estimate_;
  }

  const ScanPrior prior = priorAt(stamp, prior_motion);
  const double dt = prior.dt;
  const bool from_wheels = prior.from_wheels;
  OdometryStatus status = OdometryStatus::Ok;
  estimate_.converged = true;
  estimate_.prior_overruled = false;
  Pose2 motion = prior.motion;
  Eigen::Matrix3d motion_covariance = prior.covariance;
  Alignment icp = alignWithKey(prior, usable, key_points, status);
  if (status == OdometryStatus::Ok) acceptAlignment(icp, prior, status, motion, motion_covariance);
  if (isFallback(status)) estimate_.prior_overruled = false;
  if (from_wheels && status == OdometryStatus::Ok) {
    wheel_drift_.add(*prior_motion, motion);
  } else {
    wheel_drift_.interrupt();
  }
  estimate_.wheel_drift = wheel_drift_.estimate();

  const bool fallback = isFallback(status);
  moveBy(prior, motion, motion_covariance);
  if (!fallback || from_wheels) estimate_.velocity = Eigen::Vector3d(motion.x, motion.y, motion.yaw) / dt;
  velocity_known_ = !fallback || (velocity_known_ && status != OdometryStatus::TooAbrupt);
  estimate_.status = status;
  estimate_.goodness = icp.goodness;
  estimate_.iterations = icp.iterations;
  estimate_.points = usable;
  renewKeyScan(points, count, usable, fallback);
  return estimate_;
}

}  // namespace laser_moving_obstacles
