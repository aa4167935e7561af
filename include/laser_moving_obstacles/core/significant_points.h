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
  /// Beams beyond an outline point searched for the one that tells real from apparent (eqs. 7-8: 5).
  int outline_neighbourhood = 5;
  /// m, mLen of eq. 9: both legs of an inner corner must be at least this long.
  double min_leg_length = 0.10;
  /// rad, [delta_m, delta_M] of eq. 9: interior angles of an inner corner (Table 1: 40-140 deg).
  double min_corner_angle = 40.0 * M_PI / 180.0;
  double max_corner_angle = 140.0 * M_PI / 180.0;
  /// Eccentricity test: the farthest point from the chord, beyond this fraction of it (the paper: 1/5).
  double eccentricity_ratio = 0.2;
};

/// The beam beyond an outline point that decides whether it is real or apparent (eqs. 6-8).
struct OutlineNeighbour {
  enum Kind { Farther, Nearer, Unknown } kind;
  std::uint32_t beam;  ///< the deciding beam (the outline point itself when Unknown)
};

/// The nearest beam beyond the outline point on `beam` that tells whether something hides the
/// object's end (docs/decisions/0006); `direction` -1 for the first outline point, +1 for the last.
OutlineNeighbour findOutlineNeighbour(const ScanView& scan, std::uint32_t beam, int direction,
                                     const SignificantPointParams& params);


/// Finds the significant points of every object. Keeps its working buffer between scans.
class SignificantPointFinder {
 public:
  /// Fills features.significant_points and objects[].significant_points from the polylines, in scan
  /// order: the outline points (eqs. 6-8), the inner corners (eqs. 9-10), or an eccentric point.
  void find(const ScanView& scan, const SignificantPointParams& params, const RangeNoiseModel& noise,
            ScanFeatures& features);

 private:
  struct CornerCandidate {
    std::uint32_t beam;  // the polyline vertex
    double cos_angle;    // cosine of the interior angle: the larger, the sharper
    Point2 position;     // where the legs' lines cross
  };
  /// What makes a vertex an inner corner (eqs. 9-10), worked out once per scan.
  struct CornerTest {
    float min_leg_squared = 0.f;  ///< m^2, mLen squared, compared in float
    double cos_min_angle = 0.0, cos_max_angle = 0.0;
    double min_leg_length = 0.0;  ///< m, mLen
  };
  /// vertex_sums_ of `object`, whose polyline is `vertices` (`count` of them), and its centroid.
  void sumVertexRuns(const ScanFeatures& features, ScanObject& object, const std::uint32_t* vertices,
                     std::size_t count);
  /// candidates_: the vertices of the polyline whose legs make an inner corner.
  void findCornerCandidates(const Point2* points, const std::uint32_t* vertices, std::size_t count,
                            const CornerTest& test);
  /// Adds the sharpest of candidates_ within mLen of each other, in scan order.
  void addInnerCorners(std::uint32_t object_index, float min_leg_squared, ScanFeatures& features);

  std::vector<CornerCandidate> candidates_;
  /// Running sums of x, y, xx, xy, yy over the object's beams before and through a polyline vertex.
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
