#pragma once

#include <set>
#include <string>
#include <vector>

#include "laser_moving_obstacles/core/detector_params.h"

namespace laser_moving_obstacles {

/// What reading a parameter file gave.
struct ParamsFileResult {
  std::string error;                      ///< empty when the file was read
  std::vector<std::string> unknown_keys;  ///< top-level keys that are not pipeline parameters
};

/// Keys of a parameter file that the ROS node reads itself (kNodeSettingSpecs: frames, TF, markers).
inline const std::set<std::string>& nodeSettingNames() {
  static const std::set<std::string> names = [] {
    std::set<std::string> settings;
    for (const ParameterSpec& spec : kNodeSettingSpecs) settings.insert(spec.name);
    return settings;
  }();
  return names;
}

/// Overrides `params` with a YAML file of `name: value` lines (as config/default.yaml); unknown keys
/// are returned. While MRPT parses it, stderr goes to a temporary file (other threads' output is lost).
ParamsFileResult loadDetectorParamsFile(const std::string& path, DetectorParams& params);

}  // namespace laser_moving_obstacles
