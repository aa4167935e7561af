#pragma once

#include <cmath>

namespace laser_moving_obstacles {

/// The smallest float at least `bound`: comparing a float with it gives what comparing the float,
/// widened to double, with `bound` gives.
inline float floatAtLeast(double bound) {
  const float rounded = static_cast<float>(bound);
  return static_cast<double>(rounded) < bound ? std::nextafter(rounded, INFINITY) : rounded;
}

}  // namespace laser_moving_obstacles
