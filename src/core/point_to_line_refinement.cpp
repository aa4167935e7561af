#include "laser_moving_obstacles/core/point_to_line_refinement.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace laser_moving_obstacles {

namespace {

/// Index of the first used point from `start` in direction `step` at least `span` from it, over
/// used points no farther than `gap` apart and at most `max_beams` beams; -1 when none.
long pointAtSpan(const Point2* points, std::size_t count, const std::vector<std::uint8_t>& used,
                 std::size_t start, int step, float span_squared, float gap_squared, int max_beams) {
  long previous = static_cast<long>(start);
  for (int k = 1; k <= max_beams; ++k) {
    const long index = static_cast<long>(start) + step * k;
    if (index < 0 || index >= static_cast<long>(count) || !used[static_cast<std::size_t>(index)]) return -1;
    if ((points[index] - points[previous]).squaredNorm() > gap_squared) return -1;
    if ((points[index] - points[start]).squaredNorm() >= span_squared) return index;
    previous = index;
  }
  return -1;
}

}  // namespace

void surfacePoints(const Point2* points, std::size_t count, const std::vector<std::uint8_t>& used, double span,
                   double gap, std::vector<SurfacePoint>& surface) {
  constexpr int kMaxBeams = 20;
  const float span_squared = static_cast<float>(span * span);
  const float gap_squared = static_cast<float>(gap * gap);
  surface.clear();
  for (std::size_t i = 0; i < count; ++i) {
    if (!used[i]) continue;
    SurfacePoint point{points[i]};
    const long before = pointAtSpan(points, count, used, i, -1, span_squared, gap_squared, kMaxBeams);
    const long after = pointAtSpan(points, count, used, i, +1, span_squared, gap_squared, kMaxBeams);
    if (before >= 0 && after >= 0) {
      const Eigen::Vector2f tangent = points[after] - points[before];
      const float length = tangent.norm();
      if (length > 0.f) {
        point.normal = Eigen::Vector2f(-tangent.y() / length, tangent.x() / length);
        point.has_normal = true;
      }
    }
    surface.push_back(point);
  }
}

// Residual r = n . (R p + t - q) of the query point p against the line (q, n); its Jacobian with
// respect to (x, y, yaw) is (n_x, n_y, n . dR/dyaw p).
PointToLineRefinement::Match PointToLineRefinement::match(const Pose2& pose, const Point2& p,
                                                          const SurfacePoint& surface) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double px = p.x(), py = p.y();
  const double x = c * px - s * py + pose.x, y = s * px + c * py + pose.y;
  const double nx = surface.normal.x(), ny = surface.normal.y();
  return Match{nx * (x - surface.point.x()) + ny * (y - surface.point.y()),
               Eigen::Vector3d(nx, ny, nx * (-s * px - c * py) + ny * (c * px - s * py))};
}

// Tukey's biweight w = (1 - (r/k)^2)^2 within k = 4.685 robust sigmas (95 % efficiency on
// Gaussian residuals), 0 beyond; sigma = 1.4826 times the median |r|, at least min_sigma.
PointToLineRefinement::Normal PointToLineRefinement::weighted(double min_sigma) {
  magnitudes_.clear();
  for (const Match& m : matches_) magnitudes_.push_back(std::fabs(m.residual));
  const auto middle = magnitudes_.begin() + static_cast<long>(magnitudes_.size() / 2);
  std::nth_element(magnitudes_.begin(), middle, magnitudes_.end());
  const double sigma = std::max(1.4826 * *middle, min_sigma);
  const double k = 4.685 * sigma;
  Normal normal;
  for (const Match& m : matches_) {
    const double u = m.residual / k;
    if (!(std::fabs(u) < 1.0)) continue;
    const double weight = (1.0 - u * u) * (1.0 - u * u);
    normal.hessian += weight * m.jacobian * m.jacobian.transpose();
    normal.gradient += weight * m.residual * m.jacobian;
    normal.weighted_squares += weight * m.residual * m.residual;
    normal.weights += weight;
  }
  return normal;
}

// MAP step: the residuals' information (H / sigma^2) and the start's (`start_information`, about
// `start`) together. Along a direction no line constrains well (a corridor's axis) the start's
// information dominates and the pose stays near where it started.
bool PointToLineRefinement::step(const Normal& normal, const Pose2& start, const Eigen::Matrix3d& start_information,
                                 Pose2& pose) {
  const double variance = normal.weights > 0.0 ? std::max(normal.weighted_squares / normal.weights, 1e-12) : 1.0;
  const Eigen::Vector3d from_start(pose.x - start.x, pose.y - start.y, wrapAngle(pose.yaw - start.yaw));
  const Eigen::Matrix3d information = normal.hessian / variance + start_information;
  const Eigen::Vector3d gradient = normal.gradient / variance + start_information * from_start;
  const Eigen::Vector3d delta = -information.ldlt().solve(gradient);
  if (!delta.allFinite()) return false;
  pose = Pose2(pose.x + delta.x(), pose.y + delta.y(), wrapAngle(pose.yaw + delta.z()));
  return true;
}

}  // namespace laser_moving_obstacles
