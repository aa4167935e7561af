#include "laser_moving_obstacles/core/simplification.h"

#include <algorithm>
#include <cmath>

namespace laser_moving_obstacles {

namespace {

/// Index (into the object's beams) of the end of the leg that leaves `from` forwards: at least
/// `beams` beams on, and farther until the leg is at least `min_length` long or the object ends.
std::size_t forwardLegEnd(const std::uint32_t* beams, std::size_t count, std::size_t from,
                          int min_beams, double min_length_squared, const ScanFeatures& features) {
  const Point2& origin = features.point(beams[from]);
  std::size_t end = std::min(count - 1, from + static_cast<std::size_t>(std::max(min_beams, 1)));
  while (end + 1 < count && (features.point(beams[end]) - origin).squaredNorm() < min_length_squared) {
    ++end;
  }
  return end;
}

/// Index of the start of the leg that arrives at `to`: the last kept point `anchor`, or an earlier
/// beam while the leg is shorter than `min_length`.
std::size_t backwardLegStart(const std::uint32_t* beams, std::size_t to, std::size_t anchor,
                             int min_beams, double min_length_squared, const ScanFeatures& features) {
  const Point2& target = features.point(beams[to]);
  const std::size_t span = static_cast<std::size_t>(std::max(min_beams, 1));
  std::size_t start = std::min(anchor, to >= span ? to - span : 0);
  while (start > 0 && (target - features.point(beams[start])).squaredNorm() < min_length_squared) {
    --start;
  }
  return start;
}

}  // namespace

// Eqs. 2-5. Eq. 2's beta_{i,j} is the angle between the leg i->j and the beam of j, so the leg's
// direction is the beam's angle plus beta; eq. 3 compares the betas of the leg arriving at l_i
// (from the last kept point, k points back) and of the leg leaving it. Read geometrically, that
// difference, once the rotation of the beam between the two legs is added back (the printed
// formula omits it), is the angle the outline turns at l_i. We measure that turn directly from
// the two legs' vectors. Eq. 4's operators are read so that M is a maximum, as the text says: a
// point is dropped while the turn is below p and fewer than M points have been dropped in a row.
// Eq. 5 averages the direction over m beams: here each leg spans at least m beams, and at least
// min_leg_length metres, so that range noise on closely spaced beams does not count as a turn.
void simplifyObjects(const SimplificationParams& params, ScanFeatures& features) {
  features.polyline_beams.clear();
  const double cos_threshold = std::cos(params.angle_threshold);
  const double min_length_squared = params.min_leg_length * params.min_leg_length;
  for (ScanObject& object : features.objects) {
    object.polyline.begin = static_cast<std::uint32_t>(features.polyline_beams.size());
    const std::uint32_t* beams = features.segment_beams.data() + object.beams.begin;
    const std::size_t count = object.beams.size();
    features.polyline_beams.push_back(beams[0]);
    std::size_t anchor = 0;  // last kept point
    int skipped = 0;
    for (std::size_t i = 1; i + 1 < count; ++i) {
      bool keep = skipped >= params.max_skipped;
      if (!keep) {
        const std::size_t start =
            backwardLegStart(beams, i, anchor, params.angle_beams, min_length_squared, features);
        const std::size_t end = forwardLegEnd(beams, count, i, params.angle_beams,
                                              min_length_squared, features);
        const Point2& here = features.point(beams[i]);
        const Eigen::Vector2d arriving = (here - features.point(beams[start])).cast<double>();
        const Eigen::Vector2d leaving = (features.point(beams[end]) - here).cast<double>();
        // turn < p  <=>  cos(turn) > cos(p)
        keep = arriving.dot(leaving) <= cos_threshold * arriving.norm() * leaving.norm();
      }
      if (keep) {
        features.polyline_beams.push_back(beams[i]);
        anchor = i;
        skipped = 0;
      } else {
        ++skipped;
      }
    }
    if (count > 1) features.polyline_beams.push_back(beams[count - 1]);
    object.polyline.end = static_cast<std::uint32_t>(features.polyline_beams.size());
  }
}

}  // namespace laser_moving_obstacles
