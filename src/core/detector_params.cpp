#include "laser_moving_obstacles/core/detector_params.h"

#include <cmath>
#include <sstream>

namespace laser_moving_obstacles {

namespace {

/// Collects the first failed check.
class Checker {
 public:
  void require(bool condition, const char* name, double value, const char* rule) {
    if (condition || !problem_.empty()) return;
    std::ostringstream text;
    text << name << " = " << value << ": " << rule;
    problem_ = text.str();
  }
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

bool positive(double value) { return std::isfinite(value) && value > 0.0; }
bool nonNegative(double value) { return std::isfinite(value) && value >= 0.0; }
bool fraction(double value) { return nonNegative(value) && value <= 1.0; }

}  // namespace

std::string describeDetectorParamsProblem(const DetectorParams& params) {
  Checker check;
  const PerceptionParams& perception = params.perception;
  check.require(nonNegative(perception.min_range), "min_range", perception.min_range, "must be >= 0 m");
  check.require(nonNegative(perception.body_mask.max_range) && perception.body_mask.max_range <= kMaxPhysicalRange,
                "body_max_range", perception.body_mask.max_range, "must be in [0, 1000] m");

  const RangeNoiseModel& noise = perception.noise;
  check.require(positive(noise.sigma_near), "noise_sigma_near", noise.sigma_near, "must be > 0 m");
  check.require(positive(noise.sigma_far), "noise_sigma_far", noise.sigma_far, "must be > 0 m");
  check.require(nonNegative(noise.near_range), "noise_near_range", noise.near_range, "must be >= 0 m");
  check.require(std::isfinite(noise.far_range) && noise.far_range >= noise.near_range, "noise_far_range",
                noise.far_range, "must be >= noise_near_range");

  const SegmentationParams& segmentation = perception.segmentation;
  check.require(positive(segmentation.break_grazing_angle) && segmentation.break_grazing_angle < M_PI / 2,
                "break_grazing_angle", segmentation.break_grazing_angle, "must be in (0, pi/2) rad");
  check.require(nonNegative(segmentation.break_noise_sigmas), "break_noise_sigmas",
                segmentation.break_noise_sigmas, "must be >= 0");
  // Segmentation keeps a threshold per gap size: a gap is small, a few beams (the paper's 3).
  check.require(segmentation.max_gap_beams >= 0 && segmentation.max_gap_beams <= 1000, "max_gap_beams",
                segmentation.max_gap_beams, "must be 0-1000 beams");
  check.require(positive(segmentation.gap_ellipse_sigmas), "gap_ellipse_sigmas",
                segmentation.gap_ellipse_sigmas, "must be > 0");
  check.require(segmentation.min_object_beams >= 1, "min_object_beams", segmentation.min_object_beams,
                "must be >= 1");

  const SimplificationParams& simplification = perception.simplification;
  check.require(positive(simplification.angle_threshold) && simplification.angle_threshold <= M_PI / 2,
                "simplify_angle_threshold", simplification.angle_threshold, "must be in (0, pi/2] rad");
  check.require(simplification.max_skipped >= 0, "simplify_max_skipped", simplification.max_skipped,
                "must be >= 0");
  check.require(simplification.angle_beams >= 1, "simplify_angle_beams", simplification.angle_beams,
                "must be >= 1");
  check.require(nonNegative(simplification.min_leg_length), "simplify_min_leg_length",
                simplification.min_leg_length, "must be >= 0 m");

  const SignificantPointParams& significant = perception.significant_points;
  check.require(significant.outline_neighbourhood >= 1, "outline_neighbourhood",
                significant.outline_neighbourhood, "must be >= 1");
  check.require(nonNegative(significant.min_leg_length), "corner_min_leg_length", significant.min_leg_length,
                "must be >= 0 m");
  check.require(nonNegative(significant.min_corner_angle), "corner_min_angle", significant.min_corner_angle,
                "must be >= 0 rad");
  check.require(std::isfinite(significant.max_corner_angle) && significant.max_corner_angle <= M_PI &&
                    significant.max_corner_angle >= significant.min_corner_angle,
                "corner_max_angle", significant.max_corner_angle, "must be in [corner_min_angle, pi] rad");
  check.require(positive(significant.eccentricity_ratio), "eccentricity_ratio", significant.eccentricity_ratio,
                "must be > 0");

  const MotionDetectorParams& d = params.detection;
  check.require(positive(d.match_distance), "match_distance", d.match_distance, "must be > 0 m");
  check.require(nonNegative(d.tracker.max_object_speed), "max_object_speed",
                d.tracker.max_object_speed, "must be >= 0 m/s");
  check.require(std::isfinite(d.max_match_distance) && d.max_match_distance >= d.match_distance,
                "max_match_distance", d.max_match_distance, "must be >= match_distance");
  check.require(positive(d.max_scan_interval), "max_scan_interval", d.max_scan_interval, "must be > 0 s");
  check.require(std::isfinite(d.static_surface_fraction) && d.static_surface_fraction > 0.0 && d.static_surface_fraction <= 1.01,
                "static_surface_fraction", d.static_surface_fraction, "must be in (0, 1] (above 1: never)");
  check.require(nonNegative(d.static_surface_tolerance), "static_surface_tolerance",
                d.static_surface_tolerance, "must be >= 0 m");
  check.require(std::isfinite(d.free_space_entry_fraction) && d.free_space_entry_fraction > 0.0,
                "free_space_entry_fraction", d.free_space_entry_fraction, "must be in (0, 1] (above 1: never)");
  check.require(positive(d.free_space_entry_age), "free_space_entry_age", d.free_space_entry_age, "must be > 0 s");

  const ObjectTrackerParams& t = d.tracker;
  check.require(t.paper_min_observations >= 1, "paper_min_observations", t.paper_min_observations, "must be >= 1");
  check.require(t.paper_window_scans >= 1, "paper_window_scans", t.paper_window_scans, "must be >= 1");
  check.require(positive(t.paper_displacement_threshold), "paper_displacement_threshold",
                t.paper_displacement_threshold, "must be > 0 m");
  check.require(positive(t.window_duration), "window_duration", t.window_duration, "must be > 0 s");
  check.require(positive(t.gait_cycle_duration), "gait_cycle_duration", t.gait_cycle_duration, "must be > 0 s");
  check.require(nonNegative(t.min_observation_time), "min_observation_time",
                t.min_observation_time, "must be >= 0 s");
  check.require(positive(t.moving_speed), "moving_speed", t.moving_speed, "must be > 0 m/s");
  check.require(fraction(t.static_speed_ratio), "static_speed_ratio", t.static_speed_ratio, "must be in [0, 1]");
  check.require(nonNegative(t.min_speed_significance),
                "min_speed_significance", t.min_speed_significance, "must be >= 0");
  check.require(nonNegative(t.corroborated_speed_significance), "corroborated_speed_significance",
                t.corroborated_speed_significance, "must be >= 0");
  check.require(nonNegative(t.corroboration_max_extent), "corroboration_max_extent",
                t.corroboration_max_extent, "must be >= 0 m");
  check.require(fraction(t.min_real_fraction), "min_real_fraction", t.min_real_fraction, "must be in [0, 1]");
  const GroupTrackerParams& g = d.groups;
  check.require(positive(g.member_max_extent), "group_member_max_extent", g.member_max_extent, "must be > 0 m");
  check.require(positive(g.link_distance), "group_link_distance", g.link_distance, "must be > 0 m");
  check.require(g.max_span >= g.link_distance, "group_max_span", g.max_span, "must be >= group_link_distance");
  check.require(positive(g.association_distance), "group_association_distance", g.association_distance,
                "must be > 0 m");
  check.require(nonNegative(g.memory), "group_memory", g.memory, "must be >= 0 s");
  check.require(positive(t.position_sigma), "position_sigma", t.position_sigma, "must be > 0 m");
  check.require(nonNegative(t.lost_track_memory), "lost_track_memory", t.lost_track_memory, "must be >= 0 s");
  const HiddenObstacleParams& h = params.detection.hidden;
  check.require(nonNegative(h.memory), "hidden_obstacle_memory", h.memory, "must be >= 0 s");
  check.require(nonNegative(h.reach), "hidden_obstacle_reach", h.reach, "must be >= 0 m");
  check.require(nonNegative(h.covered_distance), "hidden_obstacle_covered_distance", h.covered_distance,
                "must be >= 0 m");
  check.require(positive(h.free_radius), "hidden_obstacle_free_radius", h.free_radius, "must be > 0 m");
  check.require(nonNegative(t.lost_track_distance), "lost_track_distance", t.lost_track_distance,
                "must be >= 0 m");

  const LaserOdometryParams& o = d.odometry;
  check.require(o.max_iterations >= 1 && o.max_iterations <= 100000, "icp_max_iterations", o.max_iterations,
                "must be 1-100000");
  check.require(positive(o.initial_match_distance), "icp_initial_match_distance", o.initial_match_distance,
                "must be > 0 m");
  check.require(positive(o.final_match_distance) && o.final_match_distance <= o.initial_match_distance,
                "icp_final_match_distance", o.final_match_distance, "must be in (0, icp_initial_match_distance] m");
  check.require(positive(o.threshold_decay) && o.threshold_decay < 1.0, "icp_threshold_decay", o.threshold_decay,
                "must be in (0, 1)");
  check.require(o.decimation >= 1, "icp_decimation", o.decimation, "must be >= 1");
  check.require(o.point_to_line_iterations >= 0 && o.point_to_line_iterations <= 1000,
                "icp_point_to_line_iterations", o.point_to_line_iterations, "must be 0-1000");
  check.require(positive(o.point_to_line_match_distance), "icp_point_to_line_match_distance",
                o.point_to_line_match_distance, "must be > 0 m");
  check.require(positive(o.key_scan_distance), "key_scan_distance", o.key_scan_distance, "must be > 0 m");
  check.require(positive(o.key_scan_angle), "key_scan_angle", o.key_scan_angle, "must be > 0 rad");
  check.require(fraction(o.min_goodness), "odometry_min_goodness", o.min_goodness, "must be in [0, 1]");
  check.require(positive(o.max_speed), "odometry_max_speed", o.max_speed, "must be > 0 m/s");
  check.require(positive(o.max_yaw_rate), "odometry_max_yaw_rate", o.max_yaw_rate, "must be > 0 rad/s");
  check.require(positive(o.max_acceleration), "odometry_max_acceleration", o.max_acceleration, "must be > 0 m/s^2");
  check.require(positive(o.max_angular_acceleration), "odometry_max_angular_acceleration",
                o.max_angular_acceleration, "must be > 0 rad/s^2");
  return check.problem();
}

}  // namespace laser_moving_obstacles
