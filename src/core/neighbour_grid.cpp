#include "laser_moving_obstacles/core/neighbour_grid.h"

#include <algorithm>
#include <cmath>

namespace laser_moving_obstacles {

namespace {

/// Cells this far from the origin and beyond are one (2^30 cells of at least 1 mm: 1000 km).
constexpr double kLargestCell = 1073741824.0;
/// m, the smallest cell: a radius of zero still files positions.
constexpr double kSmallestCellSide = 1e-3;
/// Up to this many positions, every one is a candidate (BM_CrowdTracking: the grid costs more
/// than the pairs it saves below about 100 objects in view, 40 of them small).
constexpr std::size_t kFewPositions = 48;

}  // namespace

void NeighbourGrid::build(const std::vector<Eigen::Vector2d>& positions, double radius) {
  cell_ = std::max(radius, kSmallestCellSide);
  entries_.clear();
  for (std::uint32_t k = 0; k < positions.size(); ++k) {
    std::int64_t column = 0, row = 0;
    if (cellOf(positions[k], column, row)) entries_.push_back(Entry{key(column, row), k});
  }
  few_ = entries_.size() <= kFewPositions;
  if (!few_) std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
}

bool NeighbourGrid::cellOf(const Eigen::Vector2d& place, std::int64_t& column, std::int64_t& row) const {
  if (!std::isfinite(place.x()) || !std::isfinite(place.y())) return false;
  column = static_cast<std::int64_t>(std::clamp(std::floor(place.x() / cell_), -kLargestCell, kLargestCell));
  row = static_cast<std::int64_t>(std::clamp(std::floor(place.y() / cell_), -kLargestCell, kLargestCell));
  return true;
}

namespace {
// Column and row, both within +-(2^30 + 1), take 32 bits each, offset to be non-negative.
constexpr std::int64_t kKeyOffset = std::int64_t{1} << 31;
}  // namespace

std::uint64_t NeighbourGrid::key(std::int64_t column, std::int64_t row) {
  return (static_cast<std::uint64_t>(column + kKeyOffset) << 32) | static_cast<std::uint64_t>(row + kKeyOffset);
}

std::int64_t NeighbourGrid::columnOf(std::uint64_t cell_key) {
  return static_cast<std::int64_t>(cell_key >> 32) - kKeyOffset;
}

std::int64_t NeighbourGrid::rowOf(std::uint64_t cell_key) {
  return static_cast<std::int64_t>(cell_key & 0xffffffffu) - kKeyOffset;
}

std::size_t NeighbourGrid::firstAtOrAfter(std::uint64_t cell_key) const {
  const auto first = std::lower_bound(entries_.begin(), entries_.end(), cell_key,
                                      [](const Entry& entry, std::uint64_t k) { return entry.key < k; });
  return static_cast<std::size_t>(first - entries_.begin());
}

}  // namespace laser_moving_obstacles
