#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace laser_moving_obstacles {

/// As laser_moving_obstacles/MovingObstacle: UNKNOWN = 0, STATIC = 1, MOVING = 2.
enum class ObstacleState : std::uint8_t { Unknown = 0, Static = 1, Moving = 2 };

/// The main evidence for a track's state, as laser_moving_obstacles/MovingObstacle's REASON_*.
enum class StateReason : std::uint8_t {
  TooYoung = 0,        ///< UNKNOWN: tracked, measured or moving (MovingConfirmation) too briefly to tell
  Displacement = 1,    ///< its significant points' displacement over the window (eqs. 11-16)
  FreeSpaceEntry = 2,  ///< MOVING: it lies where earlier scans saw through (MotionDetector)
  StaticSurface = 3,   ///< STATIC: it lies where earlier scans saw a surface (MotionDetector)
  Group = 4,           ///< MOVING with the group it belongs to, a walking person (GroupTracker)
  Parts = 5,           ///< a person: the state of its parts, its legs (assemblePeople)
  Hidden = 6,          ///< MOVING: unseen in this scan, predicted on its velocity (HiddenObstacles)
  SeenInPart = 7,      ///< not MOVING: seen in part (scan's edge, merged), its displacements wait
};

/// A reason in words ("displacement", "free space entry", ...), for logs and markers.
const char* reasonName(StateReason reason);

/// How an object is declared moving.
enum class ClassificationMode : std::uint8_t {
  /// Windows in seconds, thresholds in m/s: the same parameters at any scan rate.
  RateIndependent,
  /// Eq. 16 as printed: at least `paper_min_observations` observations and a displacement summed
  /// over the last `paper_window_scans` scans above `paper_displacement_threshold`.
  PaperFaithful,
};

struct MotionClassificationParams {
  ClassificationMode mode = ClassificationMode::RateIndependent;

  // Eq. 16 (paper-faithful mode).
  int paper_min_observations = 5;             ///< dim(O) >= 5
  int paper_window_scans = 10;                ///< at most 10 consecutive measurements
  double paper_displacement_threshold = 0.2;  ///< m, t

  /// m/s, fastest object to follow: the pairing gate grows by this times the scan interval, and
  /// (rate-independent mode) a faster displacement is a change of shape, not motion.
  double max_object_speed = 2.5;

  // Rate-independent mode.
  double window_duration = 0.5;        ///< s, displacements older than this are forgotten
  /// s, an object tracked for less is UNKNOWN, one whose displacements cover less not yet MOVING
  double min_observation_time = 0.2;
  double moving_speed = 0.3;           ///< m/s, an object faster than this becomes MOVING
  double static_speed_ratio = 0.6;     ///< a MOVING object becomes STATIC below ratio * moving_speed
  double min_speed_significance = 3.0; ///< speed / its standard deviation needed to become MOVING
  /// The same where the object's centroid (or a group's midpoint) corroborates the motion.
  double corroborated_speed_significance = 2.0;
  /// m, widest object whose centroid can corroborate its motion: a leg, not a surface seen in part.
  double corroboration_max_extent = 0.45;
  /// Fraction of the window's displacements that must come from real-real pairs for MOVING.
  double min_real_fraction = 0.5;
  /// m, standard deviation of an object's position from one scan (floor of the velocity covariance).
  double position_sigma = 0.02;
  /// s, a walking person's gait cycle: over it, a leg standing between steps has still moved.
  double gait_cycle_duration = 1.2;
  /// s, a MOVING (or young, fast) track whose object is seen no more is kept this long for a new
  /// object where it is expected (0: not at all; docs/decisions/0015).
  double lost_track_memory = 0.2;
  /// m, how near to a kept track's predicted position a new object must appear to continue it.
  double lost_track_distance = 0.2;
};

/// m/s, the speed that keeps a MOVING object so: below it an object holds still.
inline double holdingSpeed(const MotionClassificationParams& params) {
  return params.moving_speed * params.static_speed_ratio;
}

/// s, half of min_observation_time: the displacements movesFastWhileYoung needs.
double fastYoungObservationTime(const MotionClassificationParams& params);

/// Whether a track whose displacements cover `duration` (s) at `speed` (m/s) moves fast: faster than
/// moving_speed over fastYoungObservationTime or more.
bool movesFastWhileYoung(const MotionClassificationParams& params, double duration, double speed);

/// Which MOVING decisions of a track need min_real_fraction of its displacements to be real (from
/// points that support motion, MotionSupport).
enum class RealSupport : std::uint8_t {
  Always,    ///< becoming and staying MOVING: an object, whose apparent ends slide with the shadows
  ToBecome,  ///< becoming MOVING only: a group of one
  Never,     ///< a group of several legs, whose members' own tracks show the motion (GroupTracker)
};

/// One displacement of a tracked object (or group) between two of its scans.
struct DisplacementSample {
  double stamp = 0.0;     ///< s, of the later scan
  double duration = 0.0;  ///< s since the previous scan of the track
  Eigen::Vector2d displacement = Eigen::Vector2d::Zero();  ///< m, fixed frame
  bool real = false;      ///< from pairs whose points support motion (MotionSupport)
  /// m, fixed frame: the track's position in its previous scan.
  Eigen::Vector2d start_position = Eigen::Vector2d::Zero();
};

/// What the samples of a window say.
struct WindowMotion {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();  ///< m, summed displacement
  double duration = 0.0;                           ///< s, covered by the samples
  std::size_t first = 0;  ///< where the window's oldest sample is stored in the history
  std::size_t count = 0;
  std::size_t real_samples = 0;
  /// m/s, of the position from the window's start to now (ends medians of three from six samples).
  double centroid_speed = 0.0;
  /// s^2, the samples' stamps weighted by their durations, summed (their mean stamp times duration).
  double duration_weighted_stamps = 0.0;
  /// The largest of the samples' displacements (the oldest among equals), and its duration.
  Eigen::Vector2d largest_displacement = Eigen::Vector2d::Zero();
  double largest_duration = 0.0;

  double speed() const { return duration > 0.0 ? sum.norm() / duration : 0.0; }
  /// m/s, of the summed displacement without the largest one (0 for fewer than two samples).
  double speedWithoutLargest() const {
    if (count < 2) return 0.0;
    const double rest = duration - largest_duration;
    return rest > 0.0 ? (sum - largest_displacement).norm() / rest : 0.0;
  }
};

/// A straight line in time through a window's positions: the centroid's own velocity.
struct CentroidFit {
  bool valid = false;  ///< at least kMinCentroidFitPositions positions spread in time
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s
  double velocity_sigma = 0.0;  ///< m/s, its standard deviation from the scatter about the line
};

/// The state of a track and its velocity over the window.
struct MotionEstimate {
  ObstacleState state = ObstacleState::Unknown;
  float confidence = 0.f;                  ///< 0..1, that the state is right
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();             ///< m/s, fixed frame
  Eigen::Matrix2d velocity_covariance = Eigen::Matrix2d::Zero();  ///< (m/s)^2
  double displacement = 0.0;  ///< m, norm of the displacement summed over the window
  /// The centroid's own velocity corroborated the displacements (corroborated_speed_significance).
  bool centroid_corroborated = false;
  StateReason reason = StateReason::TooYoung;
};

/// The displacements of one track, oldest first, and its classification from them (eq. 16 or the
/// rate-independent rule). Shared by object and group tracks.
class MotionHistory {
 public:
  void add(const DisplacementSample& sample) { samples_.push_back(sample); }
  void clear() {
    samples_.clear();
    first_kept_ = 0;
  }
  bool empty() const { return first_kept_ == samples_.size(); }
  /// How many samples are kept, and the k-th oldest of them.
  std::size_t size() const { return samples_.size() - first_kept_; }
  const DisplacementSample& sample(std::size_t k) const { return samples_[first_kept_ + k]; }
  /// m, moves every start position: the track's position was re-referenced (a split or merge).
  void shiftStartPositions(const Eigen::Vector2d& jump);

  /// Drops the samples no rule of `params` needs any more.
  void expire(double stamp, const MotionClassificationParams& params);
  /// The samples newer than `since` (s); `position` the track's current position.
  WindowMotion window(double since, const Eigen::Vector2d& position) const;

  /// Classifies the track now at `position` (fixed frame, m), first seen at `first_seen` (s), whose
  /// state was `previous`. `centroid_corroborates`: a small object, whose centroid may corroborate
  /// the displacements; only those newer than `intact_since` (s) can make it MOVING.
  MotionEstimate classify(const MotionClassificationParams& params, double stamp,
                          const Eigen::Vector2d& position, double first_seen,
                          std::uint32_t observations, ObstacleState previous,
                          RealSupport real_support = RealSupport::Always,
                          bool centroid_corroborates = false,
                          double intact_since = -INFINITY) const;
  /// The window's positions fitted by a line in time, their scatter at least half `position_sigma` (m).
  CentroidFit fitCentroid(const WindowMotion& window, const Eigen::Vector2d& position, double stamp,
                          double position_sigma) const;

  /// classify() over the samples newer than `since` (s).
  MotionEstimate classifySince(const MotionClassificationParams& params, double since, double stamp,
                               const Eigen::Vector2d& position, double first_seen,
                               std::uint32_t observations, ObstacleState previous, RealSupport real_support,
                               bool centroid_corroborates) const;

 private:
  /// The index of the oldest sample stamped after `since` (s), beyond the tolerance of durations.h.
  std::size_t firstAfter(double since) const;
  /// The window of the samples from index `first` on; the largest displacement only `with_largest`.
  template <bool with_largest>
  WindowMotion windowFrom(std::size_t first, const Eigen::Vector2d& position) const;
  /// A velocity changing linearly over a window: v + acceleration (t - mean_time).
  struct VelocityTrend {
    double mean_time = 0.0;  ///< s, duration-weighted mean stamp of the window's samples
    Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  ///< m/s^2
  };
  /// The window's mean stamp, and its acceleration where significant beyond `min_significance`
  /// along the motion, or either way when `slowing_is_motion` (docs/decisions/0012).
  VelocityTrend velocityTrend(const WindowMotion& window, double min_significance, bool slowing_is_motion) const;
  /// m^2, covariance of the window's summed displacement from the samples' residuals about
  /// `velocity` and `trend` (lag 0 and lag 1), at least that of two positions of `position_sigma`.
  Eigen::Matrix2d sumCovariance(const WindowMotion& window, const Eigen::Vector2d& velocity,
                                const VelocityTrend& trend, double position_sigma) const;
  /// How the centroid's own velocity agrees with the summed displacement: Significant when faster
  /// than moving_speed, within 45 deg and significant; Steady when twice as significant.
  enum class CentroidAgreement : std::uint8_t { None, Significant, Steady };
  CentroidAgreement centroidAgreement(const MotionClassificationParams& params, const WindowMotion& window,
                                      double stamp, const Eigen::Vector2d& position) const;

  /// The samples from first_kept_ on are kept; expired ones are erased once as many as the kept.
  std::vector<DisplacementSample> samples_;
  std::size_t first_kept_ = 0;
};

}  // namespace laser_moving_obstacles
