#include "laser_moving_obstacles/core/point_to_line_refinement.h"

#include <Eigen/Dense>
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

std::vector<SurfacePoint> surfacePoints(const Point2* points, std::size_t count, const std::vector<std::uint8_t>& used,
                                        double span, double gap) {
  constexpr int kMaxBeams = 20;
  const float span_squared = static_cast<float>(span * span);
  const float gap_squared = static_cast<float>(gap * gap);
  std::vector<SurfacePoint> surface;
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
  return surface;
}

// Residual r = n . (R p + t - q) of the query point p against the line (q, n); its Jacobian with
// respect to (x, y, yaw) is (n_x, n_y, n . dR/dyaw p). Huber weights: w = 1 within `huber`,
// huber / |r| beyond.
void PointToLineRefinement::accumulate(const Pose2& pose, const Point2& p, const SurfacePoint& surface,
                                       double huber, Normal& normal) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double px = p.x(), py = p.y();
  const double x = c * px - s * py + pose.x, y = s * px + c * py + pose.y;
  const double nx = surface.normal.x(), ny = surface.normal.y();
  const double residual = nx * (x - surface.point.x()) + ny * (y - surface.point.y());
  const Eigen::Vector3d jacobian(nx, ny, nx * (-s * px - c * py) + ny * (c * px - s * py));
  const double magnitude = std::fabs(residual);
  const double weight = magnitude <= huber ? 1.0 : huber / magnitude;
  normal.hessian += weight * jacobian * jacobian.transpose();
  normal.gradient += weight * residual * jacobian;
  normal.squared_residuals += residual * residual;
  ++normal.matches;
}

bool PointToLineRefinement::step(const Normal& normal, Pose2& pose) {
  // Along a direction no line constrains (a corridor's axis) the step is left at zero: the
  // Hessian is solved on the directions it sees, by a pseudo-inverse of its eigen decomposition.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(normal.hessian);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::Vector3d values = solver.eigenvalues();
  if (!(values.maxCoeff() > 0.0) || !values.allFinite()) return false;
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (values[k] <= 1e-6 * values.maxCoeff()) continue;
    const Eigen::Vector3d v = solver.eigenvectors().col(k);
    delta -= v * (v.dot(normal.gradient) / values[k]);
  }
  if (!delta.allFinite()) return false;
  pose = Pose2(pose.x + delta.x(), pose.y + delta.y(), wrapAngle(pose.yaw + delta.z()));
  return true;
}

}  // namespace laser_moving_obstacles
