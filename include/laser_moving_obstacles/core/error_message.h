#pragma once

#include <string>

namespace laser_moving_obstacles {

/// The message of an exception's what() on one line: an MRPT exception's "Message:" without its
/// banner, location and call stack; any other text with its line breaks turned into "; ", and
/// every other control character into '?'.
std::string conciseErrorMessage(const std::string& what);

}  // namespace laser_moving_obstacles
