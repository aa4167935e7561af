#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "laser_moving_obstacles/core/scan_view.h"

namespace laser_moving_obstacles {

using Point2 = Eigen::Vector2f;

/// A half-open range [begin, end) of indices into one of ScanFeatures' pools.
struct IndexRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::uint32_t size() const { return end - begin; }
  bool empty() const { return end == begin; }
};

/// Where a significant point comes from (paper, "Segmentation of data points").
enum class SignificantPointKind : std::uint8_t {
  FirstOutline,  ///< the object's first beam (eqs. 6-7)
  LastOutline,   ///< the object's last beam (eqs. 6, 8)
  InnerCorner,   ///< a change of direction of the polyline (eqs. 9-10)
  Eccentric,     ///< the farthest point from the chord of a round object (eccentricity test)
};

/// No beam (SignificantPoint::occluder_beam of a point that nothing hides).
constexpr std::uint32_t kNoBeam = 0xffffffffu;

/// A point that characterises an object and can be matched between scans.
struct SignificantPoint {
  /// m, sensor frame: the beam's point, or for an inner corner where its legs' lines cross
  Point2 position;
  std::uint32_t beam = 0;       ///< index of the beam it lies on (nearest to it, for a corner)
  std::uint32_t object = 0;     ///< index into ScanFeatures::objects
  SignificantPointKind kind = SignificantPointKind::FirstOutline;
  /// An outline point where the object goes on behind an occluder (or beyond the field of view).
  bool apparent = false;
  /// For an apparent point hidden by a nearer valid beam, that beam (the occluder's edge); else kNoBeam.
  std::uint32_t occluder_beam = kNoBeam;
};

/// One segment of the scan: an object in the paper's partial segmentation.
struct ScanObject {
  IndexRange beams;               ///< into ScanFeatures::segment_beams, in scan order, gaps excluded
  IndexRange polyline;            ///< into ScanFeatures::polyline_beams: the simplified outline
  IndexRange significant_points;  ///< into ScanFeatures::significant_points
  std::uint32_t merged_gaps = 0;  ///< small gaps bridged by the reconnection of eq. 1
  /// m, sensor frame: the mean of the object's beam points (SignificantPointFinder); NaN until known.
  Eigen::Vector2d centroid = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// m, what a beam saw: its point's range; +inf where it returned nothing; NaN where it tells
/// nothing (invalid, too close, or statuses unknown).
inline float rangeOfBeam(const std::vector<Point2>& points, const std::vector<BeamStatus>& beam_status,
                         std::size_t beam) {
  const Point2& p = points[beam];
  if (p.allFinite()) return p.norm();
  const bool no_return = beam_status.size() == points.size() && beam_status[beam] == BeamStatus::NoReturn;
  return no_return ? std::numeric_limits<float>::infinity() : std::numeric_limits<float>::quiet_NaN();
}

/// Everything the per-scan perception finds in one scan, in the sensor frame; pools reused.
struct ScanFeatures {
  ScanGeometry geometry;                              ///< of the scan these features come from
  std::vector<Point2> points;                         ///< one per beam; NaN where the beam is invalid
  std::vector<BeamStatus> beam_status;                ///< one per beam (empty: unknown, every NaN invalid)
  std::vector<std::uint32_t> segment_beams;           ///< beam indices of all objects
  std::vector<std::uint32_t> polyline_beams;          ///< beam indices of the simplified outlines
  std::vector<SignificantPoint> significant_points;   ///< of all objects, grouped by object
  std::vector<ScanObject> objects;

  void clear() {
    points.clear();
    beam_status.clear();
    segment_beams.clear();
    polyline_beams.clear();
    significant_points.clear();
    objects.clear();
  }
  const Point2& point(std::uint32_t beam) const { return points[beam]; }
  /// m, what a beam saw (rangeOfBeam).
  float beamRange(std::size_t beam) const { return rangeOfBeam(points, beam_status, beam); }
  /// Whether an object takes the scan's first or last beam: it may go on beyond the field of view.
  bool cutByScanEdge(const ScanObject& object) const {
    if (object.beams.empty() || points.empty()) return false;
    return segment_beams[object.beams.begin] == 0 || segment_beams[object.beams.end - 1] + 1 == points.size();
  }
  /// m, diagonal of the bounding box of an object's valid beam points (or its significant points).
  double extent(const ScanObject& object) const {
    BoundingBox box = beamBox(object, std::numeric_limits<double>::infinity());
    if (!box.any) {
      for (std::uint32_t k = object.significant_points.begin; k < object.significant_points.end; ++k) {
        box.low = box.low.cwiseMin(significant_points[k].position);
        box.high = box.high.cwiseMax(significant_points[k].position);
        box.any = true;
      }
    }
    return box.any ? box.diagonal() : 0.0;
  }
  /// extent(object) <= limit, leaving a large object's beams once its box is clearly wider.
  bool extentWithin(const ScanObject& object, double limit) const {
    // Beyond this the float norm of the diagonal exceeds `limit` whatever its rounding.
    const BoundingBox box = beamBox(object, limit * limit * (1.0 + 1e-5));
    if (box.wider) return false;
    return box.any ? box.diagonal() <= limit : extent(object) <= limit;
  }

 private:
  struct BoundingBox {
    Eigen::Vector2f low = Eigen::Vector2f::Constant(std::numeric_limits<float>::infinity());
    Eigen::Vector2f high = Eigen::Vector2f::Constant(-std::numeric_limits<float>::infinity());
    bool any = false;    ///< it holds a point
    bool wider = false;  ///< left early: its squared diagonal passed the bound
    double diagonal() const { return static_cast<double>((high - low).norm()); }
  };
  /// The box of an object's valid beam points, left once its squared diagonal passes `wider_squared`.
  BoundingBox beamBox(const ScanObject& object, double wider_squared) const {
    BoundingBox box;
    for (std::uint32_t k = object.beams.begin; k < object.beams.end; ++k) {
      const std::uint32_t beam = segment_beams[k];
      if (beam >= points.size() || !points[beam].allFinite()) continue;
      box.low = box.low.cwiseMin(points[beam]);
      box.high = box.high.cwiseMax(points[beam]);
      box.any = true;
      if (static_cast<double>((box.high - box.low).squaredNorm()) > wider_squared) {
        box.wider = true;
        break;
      }
    }
    return box;
  }
};

}  // namespace laser_moving_obstacles
