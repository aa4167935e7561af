#pragma once

#include <string>

namespace laser_moving_obstacles {

/// An exception's what() on one line: an MRPT exception's "Message:" alone; other text with line
/// breaks turned into "; " and other control characters into '?'.
std::string conciseErrorMessage(const std::string& what);

}  // namespace laser_moving_obstacles
