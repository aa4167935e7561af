#pragma once

#include <cstddef>
#include <cstdint>

#include "laser_moving_obstacles/core/scan_features.h"

namespace laser_moving_obstacles {

/// The points of an object whose beams are one run of neighbouring beams (most objects): side by
/// side in the scan's points, k = 0 .. beams - 1.
class ConsecutivePoints {
 public:
  ConsecutivePoints(const Point2* scan_points, std::uint32_t first_beam)
      : first_(scan_points + first_beam), first_beam_(first_beam) {}
  const Point2& operator[](std::size_t k) const { return first_[k]; }
  std::uint32_t beam(std::size_t k) const { return first_beam_ + static_cast<std::uint32_t>(k); }

 private:
  const Point2* first_;
  std::uint32_t first_beam_;
};

/// The points of any object's beams, through the beams' indices.
class IndexedPoints {
 public:
  IndexedPoints(const Point2* scan_points, const std::uint32_t* beams) : points_(scan_points), beams_(beams) {}
  const Point2& operator[](std::size_t k) const { return points_[beams_[k]]; }
  std::uint32_t beam(std::size_t k) const { return beams_[k]; }

 private:
  const Point2* points_;
  const std::uint32_t* beams_;
};

/// Calls `visit` with the object's points as ConsecutivePoints where its beams are one run, else
/// as IndexedPoints.
template <class Visit>
void visitObjectPoints(const ScanFeatures& features, const ScanObject& object, Visit&& visit) {
  const std::uint32_t* beams = features.segment_beams.data() + object.beams.begin;
  const std::size_t count = object.beams.size();
  if (count > 0 && beams[count - 1] - beams[0] + 1 == count) {
    visit(ConsecutivePoints(features.points.data(), beams[0]));
  } else {
    visit(IndexedPoints(features.points.data(), beams));
  }
}

}  // namespace laser_moving_obstacles
