#include "laser_moving_obstacles/core/detector_params.h"

#include <cmath>
#include <sstream>

#include "laser_moving_obstacles/core/perception_params_check.h"

namespace laser_moving_obstacles {

std::string describeDetectorParamsProblem(const DetectorParams& params) {
  const std::string perception = describePerceptionParamsProblem(params.perception);
  if (!perception.empty()) return perception;

  std::string problem;
  auto require = [&problem](bool condition, const char* name, double value, const char* rule) {
    if (condition || !problem.empty()) return;
    std::ostringstream text;
    text << name << " = " << value << ": " << rule;
    problem = text.str();
  };
  auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  auto fraction = [](double value) { return std::isfinite(value) && value >= 0.0 && value <= 1.0; };

  const MotionDetectorParams& d = params.detection;
  require(positive(d.match_distance), "match_distance", d.match_distance, "must be > 0 m");
  require(std::isfinite(d.max_object_speed) && d.max_object_speed >= 0.0, "max_object_speed",
          d.max_object_speed, "must be >= 0 m/s");
  require(std::isfinite(d.max_match_distance) && d.max_match_distance >= d.match_distance,
          "max_match_distance", d.max_match_distance, "must be >= match_distance");
  require(positive(d.max_scan_interval), "max_scan_interval", d.max_scan_interval, "must be > 0 s");
  require(std::isfinite(d.static_surface_fraction) && d.static_surface_fraction > 0.0 && d.static_surface_fraction <= 1.01,
          "static_surface_fraction", d.static_surface_fraction, "must be in (0, 1] (above 1: never)");
  require(std::isfinite(d.static_surface_tolerance) && d.static_surface_tolerance >= 0.0, "static_surface_tolerance",
          d.static_surface_tolerance, "must be >= 0 m");

  const ObjectTrackerParams& t = d.tracker;
  require(t.paper_min_observations >= 1, "paper_min_observations", t.paper_min_observations, "must be >= 1");
  require(t.paper_window_scans >= 1, "paper_window_scans", t.paper_window_scans, "must be >= 1");
  require(positive(t.paper_displacement_threshold), "paper_displacement_threshold",
          t.paper_displacement_threshold, "must be > 0 m");
  require(positive(t.window_duration), "window_duration", t.window_duration, "must be > 0 s");
  require(std::isfinite(t.min_observation_time) && t.min_observation_time >= 0.0, "min_observation_time",
          t.min_observation_time, "must be >= 0 s");
  require(positive(t.moving_speed), "moving_speed", t.moving_speed, "must be > 0 m/s");
  require(fraction(t.static_speed_ratio), "static_speed_ratio", t.static_speed_ratio, "must be in [0, 1]");
  require(std::isfinite(t.min_speed_significance) && t.min_speed_significance >= 0.0,
          "min_speed_significance", t.min_speed_significance, "must be >= 0");
  require(fraction(t.min_real_fraction), "min_real_fraction", t.min_real_fraction, "must be in [0, 1]");
  require(positive(t.position_sigma), "position_sigma", t.position_sigma, "must be > 0 m");

  const LaserOdometryParams& o = d.odometry;
  require(o.max_iterations >= 1, "icp_max_iterations", o.max_iterations, "must be >= 1");
  require(positive(o.initial_match_distance), "icp_initial_match_distance", o.initial_match_distance,
          "must be > 0 m");
  require(positive(o.final_match_distance) && o.final_match_distance <= o.initial_match_distance,
          "icp_final_match_distance", o.final_match_distance, "must be in (0, icp_initial_match_distance] m");
  require(positive(o.threshold_decay) && o.threshold_decay < 1.0, "icp_threshold_decay", o.threshold_decay,
          "must be in (0, 1)");
  require(o.decimation >= 1, "icp_decimation", o.decimation, "must be >= 1");
  require(std::isfinite(o.min_range) && o.min_range >= 0.0, "min_range", o.min_range, "must be >= 0 m");
  require(positive(o.key_scan_distance), "key_scan_distance", o.key_scan_distance, "must be > 0 m");
  require(positive(o.key_scan_angle), "key_scan_angle", o.key_scan_angle, "must be > 0 rad");
  require(fraction(o.min_goodness), "odometry_min_goodness", o.min_goodness, "must be in [0, 1]");
  require(positive(o.max_speed), "odometry_max_speed", o.max_speed, "must be > 0 m/s");
  require(positive(o.max_yaw_rate), "odometry_max_yaw_rate", o.max_yaw_rate, "must be > 0 rad/s");
  return problem;
}

}  // namespace laser_moving_obstacles
