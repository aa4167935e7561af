#include "laser_moving_obstacles/ros/detector_parameters.h"

#include <ros/console.h>

#include <cstring>
#include <stdexcept>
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

namespace {

const ParameterSpec& nodeSettingSpec(const char* name) {
  for (const ParameterSpec& spec : kNodeSettingSpecs)
    if (std::strcmp(spec.name, name) == 0) return spec;
  throw std::logic_error(std::string("no node setting ") + name);  // a name missing from the table
}

std::string textSetting(const ros::NodeHandle& nh, const char* name) {
  std::string value;
  nh.param<std::string>(name, value, nodeSettingSpec(name).default_text);
  return value;
}

bool boolSetting(const ros::NodeHandle& nh, const char* name) {
  bool value = false;
  nh.param(name, value, nodeSettingSpec(name).default_value != 0.0);
  return value;
}

/// A number of the node's own; its range in the table names no other parameter.
double durationSetting(const ros::NodeHandle& nh, const std::string& node_name, const char* name) {
  const ParameterSpec& spec = nodeSettingSpec(name);
  double value = spec.default_value;
  nh.param(name, value, value);
  if (withinBounds(spec, value, spec.lower.value, spec.upper.value)) return value;
  ROS_ERROR("[%s] invalid parameter %s = %g: must be in %s %s; using %g", node_name.c_str(), name, value,
            spec.range_text, spec.unit, spec.default_value);
  return spec.default_value;
}

}  // namespace

NodeSettings loadNodeSettings(const ros::NodeHandle& private_nh, const std::string& node_name) {
  NodeSettings settings;
  settings.odom_frame = textSetting(private_nh, "odom_frame");
  settings.base_frame = textSetting(private_nh, "base_frame");
  settings.use_wheel_odometry = boolSetting(private_nh, "use_wheel_odometry");
  settings.publish_tf = boolSetting(private_nh, "publish_tf");
  settings.tf_ownership_wait = durationSetting(private_nh, node_name, "tf_ownership_wait");
  settings.tf_wait = durationSetting(private_nh, node_name, "tf_wait");
  settings.marker_lifetime = durationSetting(private_nh, node_name, "marker_lifetime");
  return settings;
}

}  // namespace laser_moving_obstacles
