#pragma once

#include <cstdint>

namespace laser_moving_obstacles {

/// Ids of tracks, unique across every kind of track that one detector publishes: the objects of
/// the ObjectTracker and the people the GroupTracker assembles from them. Never 0, never reused.
class TrackIds {
 public:
  std::uint32_t take() { return next_++; }

 private:
  std::uint32_t next_ = 1;
};

}  // namespace laser_moving_obstacles
