// Generated from config/parameter_table.yaml by scripts/generate_parameter_files: do not edit.
#pragma once

#include "laser_moving_obstacles/core/detector_params.h"
#include "laser_moving_obstacles/core/parameter_spec.h"

namespace laser_moving_obstacles {

/// The pipeline's parameters, in the order forEachParameter() visits them.
inline constexpr ParameterSpec kDetectorParameterSpecs[] = {
    {"min_range", "scanner", ParameterType::Double, "m", 0.0, "0.0", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "nearer returns are the robot itself, read as too close (below range_min)"},
    {"learn_body_mask", "scanner", ParameterType::Bool, "-", 1.0, "true", {0.0, -1, true}, {0.0, -1, true}, "", "learn the beams that see the robot itself from its first 1 m or quarter turn of motion"},
    {"body_max_range", "scanner", ParameterType::Double, "m", 1.0, "1.0", {0.0, -1, true}, {1000.0, -1, true}, "[0, 1000]", "only returns this near can be learned as the robot's body"},
    {"noise_sigma_near", "scanner", ParameterType::Double, "m", 0.01, "0.01", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "range sigma up to noise_near_range (UTM-30LX datasheet, < 10 mm to 10 m)"},
    {"noise_near_range", "scanner", ParameterType::Double, "m", 10.0, "10.0", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "range up to which the sigma is noise_sigma_near"},
    {"noise_sigma_far", "scanner", ParameterType::Double, "m", 0.03, "0.03", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "range sigma from noise_far_range on (datasheet, < 30 mm to 30 m); linear in between"},
    {"noise_far_range", "scanner", ParameterType::Double, "m", 30.0, "30.0", {0.0, 4, true}, {kInfinity, -1, false}, "[noise_near_range, inf)", "range from which the sigma is noise_sigma_far"},
    {"break_grazing_angle", "segmentation", ParameterType::Double, "rad", 0.17453292519943295, "10 deg", {0.0, -1, false}, {1.5707963267948966, -1, false}, "(0, pi/2)", "neighbours stay in one segment while closer than a surface seen at this grazing angle spaces them"},
    {"break_noise_sigmas", "segmentation", ParameterType::Double, "-", 3.0, "3.0", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "noise allowance of the breakpoint threshold, in sigmas of the difference of two ranges"},
    {"max_gap_beams", "segmentation", ParameterType::Int, "beams", 3.0, "3", {0.0, -1, true}, {1000.0, -1, true}, "[0, 1000]", "segments at most this many beams apart are reconnected when eq. 1 holds (paper 3)"},
    {"gap_ellipse_sigmas", "segmentation", ParameterType::Double, "-", 1.5, "1.5", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "semi-axes of eq. 1's ellipse, in sigmas (paper 1.5)"},
    {"min_object_beams", "segmentation", ParameterType::Int, "beams", 2.0, "2", {1.0, -1, true}, {kInfinity, -1, false}, "[1, inf)", "smaller objects (isolated returns) are dropped"},
    {"simplify_angle_threshold", "simplification", ParameterType::Double, "rad", 0.4363323129985824, "25 deg", {0.0, -1, false}, {1.5707963267948966, -1, true}, "(0, pi/2]", "p of eq. 4, a point is dropped while the outline turns less than this at it (Table 1)"},
    {"simplify_max_skipped", "simplification", ParameterType::Int, "points", 5.0, "5", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "M of eq. 4, at most this many consecutive points dropped (Table 1)"},
    {"simplify_angle_beams", "simplification", ParameterType::Int, "beams", 1.0, "1", {1.0, -1, true}, {kInfinity, -1, false}, "[1, inf)", "m of eq. 5, beams a leg spans at least (Table 1)"},
    {"simplify_min_leg_length", "simplification", ParameterType::Double, "m", 0.08, "0.08", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "legs are extended to this length before their direction is measured (0, the paper's per-beam rule)"},
    {"outline_neighbourhood", "significant_points", ParameterType::Int, "beams", 5.0, "5", {1.0, -1, true}, {kInfinity, -1, false}, "[1, inf)", "beams beyond an outline point that decide real or apparent (eqs. 6-8)"},
    {"corner_min_leg_length", "significant_points", ParameterType::Double, "m", 0.1, "0.1", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "mLen of eq. 9, both legs of an inner corner at least this long"},
    {"corner_min_angle", "significant_points", ParameterType::Double, "rad", 0.6981317007977318, "40 deg", {0.0, -1, true}, {3.141592653589793, -1, true}, "[0, pi]", "delta_m of eq. 9, smallest interior angle of an inner corner (Table 1)"},
    {"corner_max_angle", "significant_points", ParameterType::Double, "rad", 2.443460952792061, "140 deg", {0.0, 18, true}, {3.141592653589793, -1, true}, "[corner_min_angle, pi]", "delta_M of eq. 9, largest interior angle of an inner corner (Table 1)"},
    {"eccentricity_ratio", "significant_points", ParameterType::Double, "-", 0.2, "0.2", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a corner-free object's farthest point from its chord is significant beyond this fraction of the chord (paper 1/5)"},
    {"match_distance", "matching", ParameterType::Double, "m", 0.15, "0.15", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "pairing gate of the significant points of a static object"},
    {"max_object_speed", "matching", ParameterType::Double, "m/s", 2.5, "2.5", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "fastest object, the gate grows by this times the scan interval; a faster displacement is a change of shape"},
    {"max_match_distance", "matching", ParameterType::Double, "m", 1.0, "1.0", {0.0, 21, true}, {kInfinity, -1, false}, "[match_distance, inf)", "largest gate"},
    {"max_scan_interval", "matching", ParameterType::Double, "s", 5.0, "5.0", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a longer gap between scans restarts tracking"},
    {"static_surface_fraction", "matching", ParameterType::Double, "-", 0.5, "0.5", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a MOVING object this much on a surface an earlier scan saw is STATIC (above 1, never)"},
    {"static_surface_tolerance", "matching", ParameterType::Double, "m", 0.03, "0.03", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "how far from that earlier surface a point may be, plus 3 sigmas of a range difference"},
    {"free_space_entry_fraction", "matching", ParameterType::Double, "-", 0.75, "0.75", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "an object this much where two earlier scans saw through is MOVING (above 1, never)"},
    {"free_space_entry_age", "matching", ParameterType::Double, "s", 0.1, "0.1", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "how much earlier the scan compared for a free-space entry is; a reported entry holds this long"},
    {"moving_confirmation_time", "matching", ParameterType::Double, "s", 0.025, "0.025", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "an object, or a person made of one object, is reported MOVING once its track has been MOVING this long (0, at once)"},
    {"paper_mode", "classification", ParameterType::Bool, "-", 0.0, "false", {0.0, -1, true}, {0.0, -1, true}, "", "eq. 16 as in the paper, in scan counts; false, the rate-independent rule"},
    {"paper_min_observations", "classification", ParameterType::Int, "scans", 5.0, "5", {1.0, -1, true}, {kInfinity, -1, false}, "[1, inf)", "dim(O) of eq. 16"},
    {"paper_window_scans", "classification", ParameterType::Int, "scans", 10.0, "10", {1.0, -1, true}, {kInfinity, -1, false}, "[1, inf)", "the window of eq. 16"},
    {"paper_displacement_threshold", "classification", ParameterType::Double, "m", 0.2, "0.2", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "t of eq. 16"},
    {"window_duration", "classification", ParameterType::Double, "s", 0.5, "0.5", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "velocity window of the default rule"},
    {"gait_cycle_duration", "classification", ParameterType::Double, "s", 1.2, "1.2", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a leg that moved over this long is still walking while it stands"},
    {"min_observation_time", "classification", ParameterType::Double, "s", 0.2, "0.2", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "UNKNOWN before; becoming MOVING takes displacements covering this long"},
    {"moving_speed", "classification", ParameterType::Double, "m/s", 0.3, "0.3", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "MOVING above this speed"},
    {"static_speed_ratio", "classification", ParameterType::Double, "-", 0.6, "0.6", {0.0, -1, true}, {1.0, -1, true}, "[0, 1]", "back to STATIC below this fraction of moving_speed"},
    {"min_speed_significance", "classification", ParameterType::Double, "-", 3.0, "3.0", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "speed over its standard deviation needed to become MOVING"},
    {"corroborated_speed_significance", "classification", ParameterType::Double, "-", 2.0, "2.0", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "the same where the object's centroid corroborates the motion"},
    {"corroboration_max_extent", "classification", ParameterType::Double, "m", 0.45, "0.45", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "widest object whose centroid can corroborate its motion (a leg, not a surface seen in part)"},
    {"min_real_fraction", "classification", ParameterType::Double, "-", 0.5, "0.5", {0.0, -1, true}, {1.0, -1, true}, "[0, 1]", "share of the window's displacements that must come from real (not apparent) points"},
    {"position_sigma", "classification", ParameterType::Double, "m", 0.02, "0.02", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "per-scan position noise of an object (floor of the velocity covariance)"},
    {"lost_track_memory", "classification", ParameterType::Double, "s", 0.2, "0.2", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "a MOVING track (or a young fast one) seen no more is kept this long to be continued (0, not at all)"},
    {"lost_track_distance", "classification", ParameterType::Double, "m", 0.2, "0.2", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "a new object this near to where a kept track is expected continues it"},
    {"hidden_obstacle_memory", "hidden_obstacles", ParameterType::Double, "s", 0.5, "0.5", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "a MOVING object seen no more is still reported this long at most (0, never)"},
    {"hidden_obstacle_reach", "hidden_obstacles", ParameterType::Double, "m", 0.2, "0.2", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "it is moved on at its velocity this far at most"},
    {"hidden_obstacle_covered_distance", "hidden_obstacles", ParameterType::Double, "m", 0.8, "0.8", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "it is not reported while a MOVING object is this near to where it is expected"},
    {"hidden_obstacle_free_radius", "hidden_obstacles", ParameterType::Double, "m", 0.1, "0.1", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "it is reported until a scan sees this disc around where it is expected empty"},
    {"group_objects", "groups", ParameterType::Bool, "-", 1.0, "true", {0.0, -1, true}, {0.0, -1, true}, "", "the legs of a person move as one, and are published as one obstacle"},
    {"group_member_max_extent", "groups", ParameterType::Double, "m", 0.45, "0.45", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "larger objects (bounding-box diagonal of their beams) are never grouped"},
    {"group_link_distance", "groups", ParameterType::Double, "m", 0.5, "0.5", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "small objects with nearer centroids form a group"},
    {"group_max_span", "groups", ParameterType::Double, "m", 0.8, "0.8", {0.0, 52, true}, {kInfinity, -1, false}, "[group_link_distance, inf)", "a group whose members spread wider is not one person"},
    {"group_association_distance", "groups", ParameterType::Double, "m", 0.6, "0.6", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a group continues the previous one whose predicted position is this near"},
    {"group_memory", "groups", ParameterType::Double, "s", 0.3, "0.3", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "a lost group waits this long to be continued; young members hold it MOVING as long"},
    {"icp_max_iterations", "odometry", ParameterType::Int, "-", 100.0, "100", {1.0, -1, true}, {100000.0, -1, true}, "[1, 100000]", "MRPT CICP maxIterations"},
    {"icp_initial_match_distance", "odometry", ParameterType::Double, "m", 0.75, "0.75", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "CICP thresholdDist, the capture range"},
    {"icp_initial_match_angle", "odometry", ParameterType::Double, "rad", 0.002617993877991494, "0.15 deg", {0.0, -1, true}, {3.141592653589793, -1, true}, "[0, pi]", "CICP thresholdAng"},
    {"icp_threshold_decay", "odometry", ParameterType::Double, "-", 0.5, "0.5", {0.0, -1, false}, {1.0, -1, false}, "(0, 1)", "CICP ALFA"},
    {"icp_final_match_distance", "odometry", ParameterType::Double, "m", 0.03, "0.03", {0.0, -1, false}, {0.0, 57, true}, "(0, icp_initial_match_distance]", "CICP smallestThresholdDist"},
    {"icp_decimation", "odometry", ParameterType::Int, "-", 1.0, "1", {1.0, -1, true}, {kInfinity, -1, false}, "[1, inf)", "CICP corresponding_points_decimation, at least"},
    {"icp_max_points", "odometry", ParameterType::Int, "points", 250.0, "250", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "the decimation grows so that at most this many points look for a match (0, off)"},
    {"icp_point_to_line_iterations", "odometry", ParameterType::Int, "steps", 0.0, "0", {0.0, -1, true}, {1000.0, -1, true}, "[0, 1000]", "Gauss-Newton steps of the point-to-line refinement after MRPT's alignment (0, off)"},
    {"icp_point_to_line_match_distance", "odometry", ParameterType::Double, "m", 0.3, "0.3", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a point farther than this from the key scan has no match in the refinement"},
    {"use_key_scan", "odometry", ParameterType::Bool, "-", 1.0, "true", {0.0, -1, true}, {0.0, -1, true}, "", "match against a key scan instead of the previous scan (no scan-to-scan bias at 40 Hz)"},
    {"key_scan_distance", "odometry", ParameterType::Double, "m", 0.1, "0.1", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "the key scan is renewed after this travel"},
    {"key_scan_angle", "odometry", ParameterType::Double, "rad", 0.17453292519943295, "10 deg", {0.0, -1, false}, {3.141592653589793, -1, true}, "(0, pi]", "... or this turn"},
    {"odometry_min_points", "odometry", ParameterType::Int, "points", 20.0, "20", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "with fewer points the prior is used"},
    {"odometry_min_goodness", "odometry", ParameterType::Double, "-", 0.3, "0.3", {0.0, -1, true}, {1.0, -1, true}, "[0, 1]", "ICP's matched fraction below which the prior is used"},
    {"odometry_max_prior_difference_distance", "odometry", ParameterType::Double, "m", 0.2, "0.2", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "ICP farther from the wheels per scan needs a second alignment from the constant-velocity guess to confirm it"},
    {"odometry_max_prior_difference_angle", "odometry", ParameterType::Double, "rad", 0.1, "0.1", {0.0, -1, false}, {3.141592653589793, -1, true}, "(0, pi]", "the same for the turn per scan"},
    {"odometry_max_speed", "odometry", ParameterType::Double, "m/s", 3.0, "3.0", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a faster ICP motion falls back to the prior"},
    {"odometry_max_yaw_rate", "odometry", ParameterType::Double, "rad/s", 3.0, "3.0", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "a faster ICP turn falls back to the prior"},
    {"odometry_max_acceleration", "odometry", ParameterType::Double, "m/s^2", 5.0, "5.0", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "without wheels, an ICP motion needing more (plus 3 sigmas of the guess) falls back; two in a row are believed"},
    {"odometry_max_angular_acceleration", "odometry", ParameterType::Double, "rad/s^2", 10.0, "10.0", {0.0, -1, false}, {kInfinity, -1, false}, "(0, inf)", "the same for the turn"},
    {"odometry_min_constraint_ratio", "odometry", ParameterType::Double, "-", 0.03, "0.03", {0.0, -1, true}, {1.0, -1, true}, "[0, 1]", "below this, a corridor; the prior is used along its free direction"},
};

/// Settings the ROS node reads itself (frames, TF, markers).
inline constexpr ParameterSpec kNodeSettingSpecs[] = {
    {"odom_frame", "node", ParameterType::String, "-", 0.0, "odom", {0.0, -1, true}, {0.0, -1, true}, "", "fixed frame of moving_obstacles, laser_odom and the TF"},
    {"base_frame", "node", ParameterType::String, "-", 0.0, "base_link", {0.0, -1, true}, {0.0, -1, true}, "", "the robot; base_frame to scan frame from TF is the scanner's mounting"},
    {"use_wheel_odometry", "node", ParameterType::Bool, "-", 1.0, "true", {0.0, -1, true}, {0.0, -1, true}, "", "TF odom_frame to base_frame from another node is the ICP prior"},
    {"publish_tf", "node", ParameterType::Bool, "-", 0.0, "false", {0.0, -1, true}, {0.0, -1, true}, "", "publish odom_frame to base_frame from the laser odometry, until another node does"},
    {"tf_ownership_wait", "node", ParameterType::Double, "s", 0.5, "0.5", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "how long to look for another publisher of that transform before publishing it"},
    {"tf_wait", "node", ParameterType::Double, "s", 0.1, "0.1", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "longest wait of a scan for the wheel odometry at its stamp (0, no wait)"},
    {"marker_lifetime", "node", ParameterType::Double, "s", 0.5, "0.5", {0.0, -1, true}, {kInfinity, -1, false}, "[0, inf)", "how long RViz keeps a marker"},
};

/// Calls visit(name, field) for every parameter of the pipeline, with the name users set it by
/// (ROS private parameters, process_bag's YAML file, dynamic_reconfigure). Fields are double, int,
/// unsigned, std::size_t or bool; the classification mode is the bool `paper_mode`.
template <class Visitor>
void forEachParameter(DetectorParams& params, Visitor&& visit) {
  visit("min_range", params.perception.min_range);
  visit("learn_body_mask", params.perception.body_mask.learn);
  visit("body_max_range", params.perception.body_mask.max_range);
  visit("noise_sigma_near", params.perception.noise.sigma_near);
  visit("noise_near_range", params.perception.noise.near_range);
  visit("noise_sigma_far", params.perception.noise.sigma_far);
  visit("noise_far_range", params.perception.noise.far_range);
  visit("break_grazing_angle", params.perception.segmentation.break_grazing_angle);
  visit("break_noise_sigmas", params.perception.segmentation.break_noise_sigmas);
  visit("max_gap_beams", params.perception.segmentation.max_gap_beams);
  visit("gap_ellipse_sigmas", params.perception.segmentation.gap_ellipse_sigmas);
  visit("min_object_beams", params.perception.segmentation.min_object_beams);
  visit("simplify_angle_threshold", params.perception.simplification.angle_threshold);
  visit("simplify_max_skipped", params.perception.simplification.max_skipped);
  visit("simplify_angle_beams", params.perception.simplification.angle_beams);
  visit("simplify_min_leg_length", params.perception.simplification.min_leg_length);
  visit("outline_neighbourhood", params.perception.significant_points.outline_neighbourhood);
  visit("corner_min_leg_length", params.perception.significant_points.min_leg_length);
  visit("corner_min_angle", params.perception.significant_points.min_corner_angle);
  visit("corner_max_angle", params.perception.significant_points.max_corner_angle);
  visit("eccentricity_ratio", params.perception.significant_points.eccentricity_ratio);
  visit("match_distance", params.detection.match_distance);
  visit("max_object_speed", params.detection.tracker.max_object_speed);
  visit("max_match_distance", params.detection.max_match_distance);
  visit("max_scan_interval", params.detection.max_scan_interval);
  visit("static_surface_fraction", params.detection.static_surface_fraction);
  visit("static_surface_tolerance", params.detection.static_surface_tolerance);
  visit("free_space_entry_fraction", params.detection.free_space_entry_fraction);
  visit("free_space_entry_age", params.detection.free_space_entry_age);
  visit("moving_confirmation_time", params.detection.moving_confirmation_time);
  {
    bool paper_mode = params.detection.tracker.mode == ClassificationMode::PaperFaithful;
    visit("paper_mode", paper_mode);
    params.detection.tracker.mode = paper_mode ? ClassificationMode::PaperFaithful : ClassificationMode::RateIndependent;
  }
  visit("paper_min_observations", params.detection.tracker.paper_min_observations);
  visit("paper_window_scans", params.detection.tracker.paper_window_scans);
  visit("paper_displacement_threshold", params.detection.tracker.paper_displacement_threshold);
  visit("window_duration", params.detection.tracker.window_duration);
  visit("gait_cycle_duration", params.detection.tracker.gait_cycle_duration);
  visit("min_observation_time", params.detection.tracker.min_observation_time);
  visit("moving_speed", params.detection.tracker.moving_speed);
  visit("static_speed_ratio", params.detection.tracker.static_speed_ratio);
  visit("min_speed_significance", params.detection.tracker.min_speed_significance);
  visit("corroborated_speed_significance", params.detection.tracker.corroborated_speed_significance);
  visit("corroboration_max_extent", params.detection.tracker.corroboration_max_extent);
  visit("min_real_fraction", params.detection.tracker.min_real_fraction);
  visit("position_sigma", params.detection.tracker.position_sigma);
  visit("lost_track_memory", params.detection.tracker.lost_track_memory);
  visit("lost_track_distance", params.detection.tracker.lost_track_distance);
  visit("hidden_obstacle_memory", params.detection.hidden.memory);
  visit("hidden_obstacle_reach", params.detection.hidden.reach);
  visit("hidden_obstacle_covered_distance", params.detection.hidden.covered_distance);
  visit("hidden_obstacle_free_radius", params.detection.hidden.free_radius);
  visit("group_objects", params.detection.groups.enabled);
  visit("group_member_max_extent", params.detection.groups.member_max_extent);
  visit("group_link_distance", params.detection.groups.link_distance);
  visit("group_max_span", params.detection.groups.max_span);
  visit("group_association_distance", params.detection.groups.association_distance);
  visit("group_memory", params.detection.groups.memory);
  visit("icp_max_iterations", params.detection.odometry.max_iterations);
  visit("icp_initial_match_distance", params.detection.odometry.initial_match_distance);
  visit("icp_initial_match_angle", params.detection.odometry.initial_match_angle);
  visit("icp_threshold_decay", params.detection.odometry.threshold_decay);
  visit("icp_final_match_distance", params.detection.odometry.final_match_distance);
  visit("icp_decimation", params.detection.odometry.decimation);
  visit("icp_max_points", params.detection.odometry.max_icp_points);
  visit("icp_point_to_line_iterations", params.detection.odometry.point_to_line_iterations);
  visit("icp_point_to_line_match_distance", params.detection.odometry.point_to_line_match_distance);
  visit("use_key_scan", params.detection.odometry.use_key_scan);
  visit("key_scan_distance", params.detection.odometry.key_scan_distance);
  visit("key_scan_angle", params.detection.odometry.key_scan_angle);
  visit("odometry_min_points", params.detection.odometry.min_points);
  visit("odometry_min_goodness", params.detection.odometry.min_goodness);
  visit("odometry_max_prior_difference_distance", params.detection.odometry.max_prior_difference_distance);
  visit("odometry_max_prior_difference_angle", params.detection.odometry.max_prior_difference_angle);
  visit("odometry_max_speed", params.detection.odometry.max_speed);
  visit("odometry_max_yaw_rate", params.detection.odometry.max_yaw_rate);
  visit("odometry_max_acceleration", params.detection.odometry.max_acceleration);
  visit("odometry_max_angular_acceleration", params.detection.odometry.max_angular_acceleration);
  visit("odometry_min_constraint_ratio", params.detection.odometry.min_constraint_ratio);
}

}  // namespace laser_moving_obstacles
