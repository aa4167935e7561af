#pragma once

#include <cmath>

namespace laser_moving_obstacles {

/// The smallest float at least `bound`. A float is at least it exactly when, widened to double, it
/// is at least `bound` (and below it exactly when below `bound`), so that a comparison of float
/// lengths with a bound worked out in double can stay in float.
inline float floatAtLeast(double bound) {
  const float rounded = static_cast<float>(bound);
  return static_cast<double>(rounded) < bound ? std::nextafter(rounded, INFINITY) : rounded;
}

}  // namespace laser_moving_obstacles
