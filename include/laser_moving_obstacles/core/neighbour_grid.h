#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace laser_moving_obstacles {

/// Positions filed in square cells of a side no shorter than the search radius, so that the
/// neighbours of a place are found in its cell and the eight around it: grouping and association
/// cost in proportion to the objects, not to their pairs. Few positions are one cell: comparing
/// them all is cheaper than sorting them. Kept between scans: no allocation once its vectors have
/// grown.
class NeighbourGrid {
 public:
  /// Files `positions` (m; not finite ones are left out: they are near nothing) in cells of
  /// `radius` (m) or more.
  void build(const std::vector<Eigen::Vector2d>& positions, double radius);

  /// Calls visit(k) for every filed position k that may lie within the radius of `place`: all
  /// of those, and some farther, each once, in no given order.
  template <class Visit>
  void forEachCandidate(const Eigen::Vector2d& place, Visit&& visit) const {
    std::int64_t column = 0, row = 0;
    if (!cellOf(place, column, row)) return;
    if (few_) {
      for (const Entry& entry : entries_) visit(entry.index);
      return;
    }
    // The three cells of a column, one above the other, are one run of keys.
    for (std::int64_t dc = -1; dc <= 1; ++dc) {
      const std::uint64_t last = key(column + dc, row + 1);
      for (std::size_t e = firstAtOrAfter(key(column + dc, row - 1)); e < entries_.size() && entries_[e].key <= last; ++e)
        visit(entries_[e].index);
    }
  }

  /// Calls visit(a, b), a < b, once for every pair of filed positions that may lie within the
  /// radius of each other: all of those, and some farther.
  template <class Visit>
  void forEachPair(Visit&& visit) const {
    if (few_) {  // entries_ in index order
      for (std::size_t a = 0; a < entries_.size(); ++a)
        for (std::size_t b = a + 1; b < entries_.size(); ++b) visit(entries_[a].index, entries_[b].index);
      return;
    }
    for (const Entry& entry : entries_) {
      const std::int64_t column = columnOf(entry.key), row = rowOf(entry.key);
      for (std::int64_t dc = -1; dc <= 1; ++dc) {
        const std::uint64_t last = key(column + dc, row + 1);
        for (std::size_t e = firstAtOrAfter(key(column + dc, row - 1)); e < entries_.size() && entries_[e].key <= last; ++e)
          if (entries_[e].index > entry.index) visit(entry.index, entries_[e].index);
      }
    }
  }

 private:
  struct Entry {
    std::uint64_t key;
    std::uint32_t index;
  };

  /// The cell of `place`; false when it is not finite.
  bool cellOf(const Eigen::Vector2d& place, std::int64_t& column, std::int64_t& row) const;
  static std::uint64_t key(std::int64_t column, std::int64_t row);
  static std::int64_t columnOf(std::uint64_t cell_key);
  static std::int64_t rowOf(std::uint64_t cell_key);
  /// The first of entries_ whose key is `cell_key` or more.
  std::size_t firstAtOrAfter(std::uint64_t cell_key) const;

  double cell_ = 1.0;           ///< m, side of a cell
  bool few_ = false;            ///< so few entries that every one is a candidate
  std::vector<Entry> entries_;  ///< sorted by key
};

}  // namespace laser_moving_obstacles
