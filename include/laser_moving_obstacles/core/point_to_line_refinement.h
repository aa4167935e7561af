#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/pose2.h"
#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// A reference scan's point with the unit normal of the surface through it, if any.
struct SurfacePoint {
  Point2 point;
  Eigen::Vector2f normal = Eigen::Vector2f::Zero();
  bool has_normal = false;
};

/// The surface points of `points[i]` where `used[i]`, into `surface`: normals from the points `span`
/// m away on either side, along runs with gaps of at most `gap` m (20 beams each way at most).
void surfacePoints(const Point2* points, std::size_t count, const std::vector<std::uint8_t>& used, double span,
                   double gap, std::vector<SurfacePoint>& surface);

/// Point-to-line refinement of a scan's alignment to a reference scan (Censi's PL-ICP metric,
/// Gauss-Newton with Tukey's biweight at the residuals' median scale; docs/decisions/0004).
class PointToLineRefinement {
 public:
  struct Params {
    int max_iterations = 10;
    double max_match_distance = 0.3;  ///< m, a query point farther from its nearest reference point has none
    double min_sigma = 0.005;         ///< m, floor of the residuals' robust scale
    /// m and rad: how far the start may be off (its sigmas, as a prior on the refined pose).
    double start_sigma_xy = 0.03;
    double start_sigma_yaw = 0.01;
  };
  struct Result {
    bool refined = false;             ///< enough matches and a finite, well-conditioned solution
    Pose2 pose;                       ///< query frame in the reference frame
    std::size_t matches = 0;
    double rms = 0.0;                 ///< m, of the point-to-line residuals at the end
    int iterations = 0;
  };

  /// `nearest(x, y, squared_distance)`: index into `reference` of the point nearest to (x, y).
  /// `query`: every `stride`-th of `count` points, in the query frame.
  template <class Nearest>
  Result refine(const Pose2& initial, const Point2* query, std::size_t count, std::size_t stride,
                const std::vector<SurfacePoint>& reference, const Params& params, Nearest nearest);

 private:
  struct Normal {  // the normal equations of one iteration
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    double weighted_squares = 0.0, weights = 0.0;
  };
  /// A query point matched to a reference point, with its residual and Jacobian at the pose.
  struct Match {
    double residual;
    Eigen::Vector3d jacobian;
  };
  /// The match of query point `p` (query frame) with the line of `surface`, at `pose`.
  static Match match(const Pose2& pose, const Point2& p, const SurfacePoint& surface);
  /// The normal equations of the matches, weighted by Tukey's biweight at their robust scale.
  Normal weighted(double min_sigma);
  /// One Gauss-Newton step from `pose` with the start as a prior; false when not finite.
  static bool step(const Normal& normal, const Pose2& start, const Eigen::Matrix3d& start_information, Pose2& pose);
  static constexpr std::size_t kMinMatches = 10;
  std::vector<Match> matches_;
  std::vector<double> magnitudes_;
};

template <class Nearest>
PointToLineRefinement::Result PointToLineRefinement::refine(const Pose2& initial, const Point2* query,
                                                           std::size_t count, std::size_t stride,
                                                           const std::vector<SurfacePoint>& reference,
                                                           const Params& params, Nearest nearest) {
  Result result;
  result.pose = initial;
  const double max_squared = params.max_match_distance * params.max_match_distance;
  stride = std::max<std::size_t>(stride, 1);
  const Eigen::Matrix3d start_information =
      Eigen::Vector3d(1.0 / (params.start_sigma_xy * params.start_sigma_xy), 1.0 / (params.start_sigma_xy * params.start_sigma_xy),
                      1.0 / (params.start_sigma_yaw * params.start_sigma_yaw)).asDiagonal();
  Normal normal;
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    matches_.clear();
    const double c = std::cos(result.pose.yaw), s = std::sin(result.pose.yaw);
    for (std::size_t i = 0; i < count; i += stride) {
      const Point2& p = query[i];
      const float x = static_cast<float>(c * p.x() - s * p.y() + result.pose.x);
      const float y = static_cast<float>(s * p.x() + c * p.y() + result.pose.y);
      float squared_distance = 0.f;
      const std::size_t index = nearest(x, y, squared_distance);
      if (index >= reference.size() || squared_distance > max_squared || !reference[index].has_normal) continue;
      matches_.push_back(match(result.pose, p, reference[index]));
    }
    if (matches_.size() < kMinMatches) return Result{false, initial};
    normal = weighted(params.min_sigma);
    Pose2 next = result.pose;
    if (!step(normal, initial, start_information, next)) return Result{false, initial};
    const Pose2 change = result.pose.inverse() * next;
    result.pose = next;
    result.iterations = iteration + 1;
    if (change.distance() < 1e-5 && std::fabs(change.yaw) < 1e-6) break;
  }
  result.refined = true;
  result.matches = matches_.size();
  result.rms = normal.weights > 0.0 ? std::sqrt(normal.weighted_squares / normal.weights) : 0.0;
  return result;
}

}  // namespace laser_moving_obstacles
