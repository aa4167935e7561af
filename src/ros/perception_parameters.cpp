#include "laser_moving_obstacles/ros/perception_parameters.h"

namespace laser_moving_obstacles {

PerceptionParams loadPerceptionParams(const ros::NodeHandle& nh) {
  PerceptionParams p;
  nh.param("noise_sigma_near", p.noise.sigma_near, p.noise.sigma_near);
  nh.param("noise_near_range", p.noise.near_range, p.noise.near_range);
  nh.param("noise_sigma_far", p.noise.sigma_far, p.noise.sigma_far);
  nh.param("noise_far_range", p.noise.far_range, p.noise.far_range);

  nh.param("break_grazing_angle", p.segmentation.break_grazing_angle, p.segmentation.break_grazing_angle);
  nh.param("break_noise_sigmas", p.segmentation.break_noise_sigmas, p.segmentation.break_noise_sigmas);
  nh.param("max_gap_beams", p.segmentation.max_gap_beams, p.segmentation.max_gap_beams);
  nh.param("gap_ellipse_sigmas", p.segmentation.gap_ellipse_sigmas, p.segmentation.gap_ellipse_sigmas);
  nh.param("min_object_beams", p.segmentation.min_object_beams, p.segmentation.min_object_beams);

  nh.param("simplify_angle_threshold", p.simplification.angle_threshold, p.simplification.angle_threshold);
  nh.param("simplify_max_skipped", p.simplification.max_skipped, p.simplification.max_skipped);
  nh.param("simplify_angle_beams", p.simplification.angle_beams, p.simplification.angle_beams);
  nh.param("simplify_min_leg_length", p.simplification.min_leg_length, p.simplification.min_leg_length);

  nh.param("outline_neighbourhood", p.significant_points.outline_neighbourhood,
           p.significant_points.outline_neighbourhood);
  nh.param("corner_min_leg_length", p.significant_points.min_leg_length, p.significant_points.min_leg_length);
  nh.param("corner_min_angle", p.significant_points.min_corner_angle, p.significant_points.min_corner_angle);
  nh.param("corner_max_angle", p.significant_points.max_corner_angle, p.significant_points.max_corner_angle);
  nh.param("eccentricity_ratio", p.significant_points.eccentricity_ratio,
           p.significant_points.eccentricity_ratio);
  return p;
}

}  // namespace laser_moving_obstacles
