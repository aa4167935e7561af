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

/// Keys of a parameter file that the ROS node reads itself (frames, TF, markers): known, but not
/// pipeline parameters (kNodeSettingSpecs).
inline const std::set<std::string>& nodeSettingNames() {
  static const std::set<std::string> names = [] {
    std::set<std::string> settings;
    for (const ParameterSpec& spec : kNodeSettingSpecs) settings.insert(spec.name);
    return settings;
  }();
  return names;
}

/// Overrides `params` with the values of a YAML file of `name: value` lines (the format of
/// config/default.yaml). Keys that forEachParameter() does not know are returned, not applied.
/// While MRPT parses the file, stderr (file descriptor 2) goes to a temporary file, to read
/// libfyaml's syntax errors: what other threads write there meanwhile is lost.
ParamsFileResult loadDetectorParamsFile(const std::string& path, DetectorParams& params);

}  // namespace laser_moving_obstacles
