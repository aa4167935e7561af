#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace laser_moving_obstacles {

/// What a beam's range says, following REP-117.
enum class BeamStatus : std::uint8_t {
  Valid,     ///< range_min <= r < range_max: a point on a surface
  NoReturn,  ///< +inf, or r >= range_max (legacy drivers report range_max for "nothing seen"),
             ///< or beyond kMaxPhysicalRange
  TooClose,  ///< -inf, or r < range_min: something is nearer than the sensor can measure
  Invalid,   ///< NaN: an erroneous or missing measurement
};

/// m: no planar laser scanner measures farther. The view treats a range beyond it as no return,
/// so that no point's squared coordinates overflow a float (MRPT's matching crashes on those).
constexpr float kMaxPhysicalRange = 1000.f;

/// Angles and limits of a scan, the fields of sensor_msgs/LaserScan that the core needs.
struct ScanGeometry {
  float angle_min = 0.f;        ///< rad, direction of beam 0 in the sensor frame
  float angle_increment = 0.f;  ///< rad between consecutive beams, > 0
  float range_min = 0.f;        ///< m
  float range_max = 0.f;        ///< m
};

/// Why a scan cannot be processed, or an empty string when it can.
std::string describeScanProblem(const ScanGeometry& geometry, std::size_t beam_count);

/// A view over a scan's ranges that does not copy them: the ROS wrapper passes msg->ranges.
/// Invalid beams are classified on access and are never turned into points.
class ScanView {
 public:
  ScanView() = default;
  ScanView(const float* ranges, std::size_t beam_count, const ScanGeometry& geometry)
      : ranges_(ranges), size_(beam_count), geometry_(geometry) {
    if (geometry_.range_max > kMaxPhysicalRange) geometry_.range_max = kMaxPhysicalRange;
  }
  template <class Container>
  ScanView(const Container& ranges, const ScanGeometry& geometry)
      : ScanView(ranges.data(), ranges.size(), geometry) {}

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const ScanGeometry& geometry() const { return geometry_; }
  const float* data() const { return ranges_; }

  float range(std::size_t beam) const { return ranges_[beam]; }
  /// rad, direction of a beam in the sensor frame.
  double angle(std::size_t beam) const {
    return geometry_.angle_min + static_cast<double>(beam) * geometry_.angle_increment;
  }

  BeamStatus status(std::size_t beam) const {
    const float r = ranges_[beam];
    if (std::isnan(r)) return BeamStatus::Invalid;
    if (r < geometry_.range_min) return BeamStatus::TooClose;  // also -inf
    if (r >= geometry_.range_max) return BeamStatus::NoReturn;  // also +inf
    return BeamStatus::Valid;
  }
  bool isValid(std::size_t beam) const { return status(beam) == BeamStatus::Valid; }

 private:
  const float* ranges_ = nullptr;
  std::size_t size_ = 0;
  ScanGeometry geometry_;
};

}  // namespace laser_moving_obstacles
