#include "laser_moving_obstacles/ros/detector_parameters.h"

#include <type_traits>

namespace laser_moving_obstacles {

DetectorParams loadDetectorParams(const ros::NodeHandle& nh) {
  DetectorParams params;
  forEachParameter(params, [&nh](const char* name, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<Field, double> || std::is_same_v<Field, bool> || std::is_same_v<Field, int>) {
      nh.param(name, field, field);
    } else {
      // unsigned counts: read as int, negative values rejected later by the check.
      int value = static_cast<int>(field);
      nh.param(name, value, value);
      field = value < 0 ? Field(0) : static_cast<Field>(value);
    }
  });
  return params;
}

}  // namespace laser_moving_obstacles
