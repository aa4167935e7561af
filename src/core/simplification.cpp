#include "laser_moving_obstacles/core/simplification.h"

#include <algorithm>
#include <cmath>

#include "laser_moving_obstacles/core/float_bound.h"
#include "laser_moving_obstacles/core/object_points.h"

namespace laser_moving_obstacles {

namespace {

/// The two legs around a candidate point, as indices into an object's beams. Both ends only move
/// forwards as the candidate does, so walking an object costs O(beams).
template <class ObjectPoints>
class LegTracker {
 public:
  /// `min_length_squared`: m^2, the squared minimum length of a leg, as floatAtLeast gives it.
  LegTracker(ObjectPoints points, std::size_t count, int min_beams, float min_length_squared)
      : points_(points), count_(count), span_(static_cast<std::size_t>(std::max(min_beams, 1))),
        min_length_squared_(min_length_squared) {}

  /// Start of the leg that arrives at `to`: the last kept point `anchor` (or `to - span` if
  /// nearer), or the nearest earlier beam from which the leg is at least min_length long.
  std::size_t backwardStart(std::size_t to, std::size_t anchor) {
    const std::size_t limit = std::min(anchor, to >= span_ ? to - span_ : 0);
    back_ = std::min(back_, limit);
    const Point2& end = at(to);
    if (back_ < limit && longEnough(at(back_ + 1), end)) {
      // Moved on to a start that is long enough: no need to look back.
      do ++back_; while (back_ < limit && longEnough(at(back_ + 1), end));
    } else {
      while (back_ > 0 && !longEnough(at(back_), end)) --back_;
    }
    return back_;
  }

  /// End of the leg that leaves `from`: at least span beams on, and farther until the leg is at
  /// least min_length long or the object ends.
  std::size_t forwardEnd(std::size_t from) {
    ahead_ = std::max(ahead_, std::min(count_ - 1, from + span_));
    const Point2& start = at(from);
    while (ahead_ + 1 < count_ && !longEnough(start, at(ahead_))) ++ahead_;
    return ahead_;
  }

  const Point2& at(std::size_t k) const { return points_[k]; }

 private:
  bool longEnough(const Point2& a, const Point2& b) const { return (b - a).squaredNorm() >= min_length_squared_; }

  ObjectPoints points_;
  std::size_t count_, span_;
  float min_length_squared_;
  std::size_t back_ = 0, ahead_ = 0;
};

/// Appends the kept points of one object of `count` beams to `kept`.
template <class ObjectPoints>
void simplifyObject(const SimplificationParams& params, float cos_threshold_squared, float min_leg_squared,
                    ObjectPoints points, std::size_t count, std::vector<std::uint32_t>& kept) {
  if (count == 0) return;
  kept.push_back(points.beam(0));
  std::size_t anchor = 0;  // last kept point
  int skipped = 0;
  LegTracker<ObjectPoints> legs(points, count, params.angle_beams, min_leg_squared);
  for (std::size_t i = 1; i + 1 < count; ++i) {
    bool keep = skipped >= params.max_skipped;
    if (!keep) {
      const std::size_t start = legs.backwardStart(i, anchor);
      const std::size_t end = legs.forwardEnd(i);
      const Point2& here = legs.at(i);
      const Point2 arriving = here - legs.at(start);
      const Point2 leaving = legs.at(end) - here;
      // turn < p  <=>  cos(turn) > cos(p), squared to spare the square roots (p < 90 deg)
      const float dot = arriving.dot(leaving);
      keep = dot <= 0.f || dot * dot <= cos_threshold_squared * arriving.squaredNorm() * leaving.squaredNorm();
    }
    if (keep) {
      kept.push_back(points.beam(i));
      anchor = i;
      skipped = 0;
    } else {
      ++skipped;
    }
  }
  if (count > 1) kept.push_back(points.beam(count - 1));
}

}  // namespace

// Eqs. 2-5, with eq. 3's difference of betas measured as the outline's turn at l_i from the two
// legs' vectors, M a maximum (eq. 4), and each leg at least m beams and min_leg_length long
// (eq. 5); see docs/decisions/0005.
void simplifyObjects(const SimplificationParams& params, ScanFeatures& features) {
  features.polyline_beams.clear();
  const float cos_threshold = static_cast<float>(std::cos(std::min(params.angle_threshold, 0.5 * M_PI)));
  const float cos_threshold_squared = cos_threshold * cos_threshold;
  // Compared with the squared lengths of float vectors, in float.
  const float min_leg_squared = floatAtLeast(params.min_leg_length * params.min_leg_length);
  for (ScanObject& object : features.objects) {
    object.polyline.begin = static_cast<std::uint32_t>(features.polyline_beams.size());
    visitObjectPoints(features, object, [&](auto points) {
      simplifyObject(params, cos_threshold_squared, min_leg_squared, points, object.beams.size(),
                     features.polyline_beams);
    });
    object.polyline.end = static_cast<std::uint32_t>(features.polyline_beams.size());
  }
}

}  // namespace laser_moving_obstacles
