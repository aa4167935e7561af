#pragma once

#include <cstddef>
#include <string>

#include "laser_moving_obstacles/core/motion_detector.h"
#include "laser_moving_obstacles/core/scan_perception.h"

namespace laser_moving_obstacles {

/// Every tunable of the pipeline: the per-scan perception and the detection after it.
struct DetectorParams {
  PerceptionParams perception;
  MotionDetectorParams detection;
};

/// Calls visit(name, field) for every parameter of the pipeline, with the name users set it by
/// (ROS private parameters, process_bag's YAML file, dynamic_reconfigure). Fields are double, int,
/// unsigned, std::size_t or bool; the classification mode is the bool `paper_mode`. This one list
/// serves every loader, so a parameter cannot be known to one and missing from another.
template <class Visitor>
void forEachParameter(DetectorParams& params, Visitor&& visit) {
  PerceptionParams& p = params.perception;
  visit("min_range", p.min_range);
  visit("learn_body_mask", p.body_mask.learn);
  visit("body_max_range", p.body_mask.max_range);
  visit("noise_sigma_near", p.noise.sigma_near);
  visit("noise_near_range", p.noise.near_range);
  visit("noise_sigma_far", p.noise.sigma_far);
  visit("noise_far_range", p.noise.far_range);
  visit("break_grazing_angle", p.segmentation.break_grazing_angle);
  visit("break_noise_sigmas", p.segmentation.break_noise_sigmas);
  visit("max_gap_beams", p.segmentation.max_gap_beams);
  visit("gap_ellipse_sigmas", p.segmentation.gap_ellipse_sigmas);
  visit("min_object_beams", p.segmentation.min_object_beams);
  visit("simplify_angle_threshold", p.simplification.angle_threshold);
  visit("simplify_max_skipped", p.simplification.max_skipped);
  visit("simplify_angle_beams", p.simplification.angle_beams);
  visit("simplify_min_leg_length", p.simplification.min_leg_length);
  visit("outline_neighbourhood", p.significant_points.outline_neighbourhood);
  visit("corner_min_leg_length", p.significant_points.min_leg_length);
  visit("corner_min_angle", p.significant_points.min_corner_angle);
  visit("corner_max_angle", p.significant_points.max_corner_angle);
  visit("eccentricity_ratio", p.significant_points.eccentricity_ratio);

  MotionDetectorParams& d = params.detection;
  visit("match_distance", d.match_distance);
  visit("max_object_speed", d.tracker.max_object_speed);
  visit("max_match_distance", d.max_match_distance);
  visit("max_scan_interval", d.max_scan_interval);
  visit("static_surface_fraction", d.static_surface_fraction);
  visit("static_surface_tolerance", d.static_surface_tolerance);
  visit("free_space_entry_fraction", d.free_space_entry_fraction);
  visit("free_space_entry_age", d.free_space_entry_age);

  ObjectTrackerParams& t = d.tracker;
  bool paper_mode = t.mode == ClassificationMode::PaperFaithful;
  visit("paper_mode", paper_mode);
  t.mode = paper_mode ? ClassificationMode::PaperFaithful : ClassificationMode::RateIndependent;
  visit("paper_min_observations", t.paper_min_observations);
  visit("paper_window_scans", t.paper_window_scans);
  visit("paper_displacement_threshold", t.paper_displacement_threshold);
  visit("window_duration", t.window_duration);
  visit("gait_cycle_duration", t.gait_cycle_duration);
  visit("min_observation_time", t.min_observation_time);
  visit("moving_speed", t.moving_speed);
  visit("static_speed_ratio", t.static_speed_ratio);
  visit("min_speed_significance", t.min_speed_significance);
  visit("corroborated_speed_significance", t.corroborated_speed_significance);
  visit("corroboration_max_extent", t.corroboration_max_extent);
  visit("min_real_fraction", t.min_real_fraction);
  visit("position_sigma", t.position_sigma);
  visit("lost_track_memory", t.lost_track_memory);
  visit("lost_track_distance", t.lost_track_distance);

  HiddenObstacleParams& h = d.hidden;
  visit("hidden_obstacle_memory", h.memory);
  visit("hidden_obstacle_reach", h.reach);
  visit("hidden_obstacle_covered_distance", h.covered_distance);
  visit("hidden_obstacle_free_radius", h.free_radius);

  GroupTrackerParams& g = d.groups;
  visit("group_objects", g.enabled);
  visit("group_member_max_extent", g.member_max_extent);
  visit("group_link_distance", g.link_distance);
  visit("group_max_span", g.max_span);
  visit("group_association_distance", g.association_distance);
  visit("group_memory", g.memory);

  LaserOdometryParams& o = d.odometry;
  visit("icp_max_iterations", o.max_iterations);
  visit("icp_initial_match_distance", o.initial_match_distance);
  visit("icp_initial_match_angle", o.initial_match_angle);
  visit("icp_threshold_decay", o.threshold_decay);
  visit("icp_final_match_distance", o.final_match_distance);
  visit("icp_decimation", o.decimation);
  visit("icp_max_points", o.max_icp_points);
  visit("icp_point_to_line_iterations", o.point_to_line_iterations);
  visit("icp_point_to_line_match_distance", o.point_to_line_match_distance);
  visit("use_key_scan", o.use_key_scan);
  visit("key_scan_distance", o.key_scan_distance);
  visit("key_scan_angle", o.key_scan_angle);
  visit("odometry_min_points", o.min_points);
  visit("odometry_min_goodness", o.min_goodness);
  visit("odometry_max_prior_difference_distance", o.max_prior_difference_distance);
  visit("odometry_max_prior_difference_angle", o.max_prior_difference_angle);
  visit("odometry_max_speed", o.max_speed);
  visit("odometry_max_yaw_rate", o.max_yaw_rate);
  visit("odometry_max_acceleration", o.max_acceleration);
  visit("odometry_max_angular_acceleration", o.max_angular_acceleration);
  visit("odometry_min_constraint_ratio", o.min_constraint_ratio);
}

/// Why a set of parameters cannot be used (the first problem, naming the parameter), or "".
std::string describeDetectorParamsProblem(const DetectorParams& params);

}  // namespace laser_moving_obstacles
