#pragma once

#include <string>

#include "laser_moving_obstacles/core/scan_perception.h"

namespace laser_moving_obstacles {

/// Why a set of perception parameters cannot be used (the first problem found, naming the
/// parameter), or an empty string when they can.
std::string describePerceptionParamsProblem(const PerceptionParams& params);

}  // namespace laser_moving_obstacles
