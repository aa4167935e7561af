#pragma once

#include <cstdint>
#include <vector>

namespace laser_moving_obstacles {

/// Greedy one-to-one assignment: goes through `candidates` in their order (the best first) and keeps
/// each whose two sides are both still free, calling `keep(candidate)`. `first(candidate)` and
/// `second(candidate)` are its indices into `first_taken` and `second_taken`, which are reset here to
/// `first_count` and `second_count` free entries. Used for pairs of significant points (shortest
/// first), object continuations (most votes first) and group tracks (nearest first).
template <class Candidates, class First, class Second, class Keep>
void assignOneToOne(const Candidates& candidates, std::size_t first_count, std::size_t second_count,
                    std::vector<std::uint8_t>& first_taken, std::vector<std::uint8_t>& second_taken,
                    First first, Second second, Keep keep) {
  first_taken.assign(first_count, 0);
  second_taken.assign(second_count, 0);
  for (const auto& candidate : candidates) {
    const auto a = first(candidate);
    const auto b = second(candidate);
    if (first_taken[a] || second_taken[b]) continue;
    first_taken[a] = 1;
    second_taken[b] = 1;
    keep(candidate);
  }
}

}  // namespace laser_moving_obstacles
