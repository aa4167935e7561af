#pragma once

#include <cstdint>
#include <vector>

#include "laser_moving_obstacles/core/leg_end_search.h"
#include "laser_moving_obstacles/core/range_noise_model.h"
#include "laser_moving_obstacles/core/scan_features.h"
#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {

/// Parameters of the significant points (eqs. 6-10 and the eccentricity test).
struct SignificantPointParams {
  /// Beams beyond an outline point (eqs. 7-8: 5) searched for the nearest one that tells whether
  /// the point is real or apparent (NaN beams tell nothing).
  int outline_neighbourhood = 5;
  /// m, mLen of eq. 9: both legs of an inner corner must be at least this long.
  double min_leg_length = 0.10;
  /// rad, [delta_m, delta_M] of eq. 9: interior angles of an inner corner (Table 1: 40-140 deg).
  double min_corner_angle = 40.0 * M_PI / 180.0;
  double max_corner_angle = 140.0 * M_PI / 180.0;
  /// An object without inner corner gets its farthest point from the chord between its outline
  /// points when that distance exceeds this fraction of the chord (the paper: 1/5).
  double eccentricity_ratio = 0.2;
};

/// The beam beyond an outline point that decides whether it is real or apparent (eqs. 6-8).
struct OutlineNeighbour {
  enum Kind { Farther, Nearer, Unknown } kind;
  std::uint32_t beam;  ///< the deciding beam (the outline point itself when Unknown)
};

/// The nearest beam beyond an outline point on `beam` that tells whether something hides the
/// object's end: `direction` is -1 for the first outline point (neighbourhood before it) and +1
/// for the last one (after it).
OutlineNeighbour findOutlineNeighbour(const ScanView& scan, std::uint32_t beam, int direction,
                                     const SignificantPointParams& params);


/// Finds the significant points of every object. Keeps its working buffer between scans.
class SignificantPointFinder {
 public:
  /// Fills features.significant_points and features.objects[].significant_points from the
  /// polylines: the two outline points, the inner corners, and an eccentric point where needed.
  /// Within an object the points are in scan order.
  /// An end whose surface goes on beyond a grazing-angle break (within the range noise) is
  /// apparent too.
  void find(const ScanView& scan, const SignificantPointParams& params, const RangeNoiseModel& noise,
            ScanFeatures& features);

 private:
  struct CornerCandidate {
    std::uint32_t beam;  // the polyline vertex
    double cos_angle;    // cosine of the interior angle: the larger, the sharper
    Point2 position;     // where the legs' lines cross
  };
  std::vector<CornerCandidate> candidates_;
  /// A polyline vertex of the object searched, for the line fits of the legs between vertices:
  /// the running sums of x, y, xx, xy, yy over the object's beams before it and through it.
  struct VertexSums {
    Eigen::Matrix<double, 5, 1> before;
    Eigen::Matrix<double, 5, 1> through;
    std::size_t position = 0;  // index of the vertex among the object's beams
  };
  std::vector<VertexSums> vertex_sums_;
  std::vector<double> reciprocals_;  // 1/n, n = 0, 1, ...: run lengths of the line fits
  LegEndSearch leg_ends_;
};

}  // namespace laser_moving_obstacles
