#include "laser_moving_obstacles/core/perception_params_check.h"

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

}  // namespace

std::string describePerceptionParamsProblem(const PerceptionParams& params) {
  Checker check;
  const RangeNoiseModel& noise = params.noise;
  check.require(positive(noise.sigma_near), "noise_sigma_near", noise.sigma_near, "must be > 0 m");
  check.require(positive(noise.sigma_far), "noise_sigma_far", noise.sigma_far, "must be > 0 m");
  check.require(nonNegative(noise.near_range), "noise_near_range", noise.near_range, "must be >= 0 m");
  check.require(std::isfinite(noise.far_range) && noise.far_range >= noise.near_range, "noise_far_range",
                noise.far_range, "must be >= noise_near_range");

  const SegmentationParams& segmentation = params.segmentation;
  check.require(positive(segmentation.break_grazing_angle) && segmentation.break_grazing_angle < M_PI / 2,
                "break_grazing_angle", segmentation.break_grazing_angle, "must be in (0, pi/2) rad");
  check.require(nonNegative(segmentation.break_noise_sigmas), "break_noise_sigmas",
                segmentation.break_noise_sigmas, "must be >= 0");
  check.require(segmentation.max_gap_beams >= 0, "max_gap_beams", segmentation.max_gap_beams, "must be >= 0");
  check.require(positive(segmentation.gap_ellipse_sigmas), "gap_ellipse_sigmas",
                segmentation.gap_ellipse_sigmas, "must be > 0");
  check.require(segmentation.min_object_beams >= 1, "min_object_beams", segmentation.min_object_beams,
                "must be >= 1");

  const SimplificationParams& simplification = params.simplification;
  check.require(positive(simplification.angle_threshold) && simplification.angle_threshold <= M_PI / 2,
                "simplify_angle_threshold", simplification.angle_threshold, "must be in (0, pi/2] rad");
  check.require(simplification.max_skipped >= 0, "simplify_max_skipped", simplification.max_skipped,
                "must be >= 0");
  check.require(simplification.angle_beams >= 1, "simplify_angle_beams", simplification.angle_beams,
                "must be >= 1");
  check.require(nonNegative(simplification.min_leg_length), "simplify_min_leg_length",
                simplification.min_leg_length, "must be >= 0 m");

  const SignificantPointParams& significant = params.significant_points;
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
  return check.problem();
}

}  // namespace laser_moving_obstacles
