#include "laser_moving_obstacles/core/detector_params_file.h"

#include <mrpt/containers/yaml.h>

#include <exception>
#include <set>
#include <type_traits>

namespace laser_moving_obstacles {

ParamsFileResult loadDetectorParamsFile(const std::string& path, DetectorParams& params) {
  ParamsFileResult result;
  try {
    const mrpt::containers::yaml document = mrpt::containers::yaml::FromFile(path);
    if (!document.isMap()) {
      result.error = path + ": not a map of parameter names to values";
      return result;
    }
    std::set<std::string> known;
    forEachParameter(params, [&](const char* name, auto& field) {
      known.insert(name);
      if (!document.has(name)) return;
      using Field = std::decay_t<decltype(field)>;
      try {
        if constexpr (std::is_same_v<Field, bool>) {
          field = document[name].template as<bool>();
        } else if constexpr (std::is_floating_point_v<Field>) {
          field = document[name].template as<double>();
        } else {
          const long value = document[name].template as<long>();
          field = value < 0 && std::is_unsigned_v<Field> ? Field(0) : static_cast<Field>(value);
        }
      } catch (const std::exception& error) {
        if (result.error.empty()) result.error = path + ": parameter " + name + ": " + error.what();
      }
    });
    for (const auto& entry : document.asMap()) {
      const std::string key = entry.first.as<std::string>();
      if (!known.count(key)) result.unknown_keys.push_back(key);
    }
  } catch (const std::exception& error) {
    result.error = path + ": " + error.what();
  }
  return result;
}

}  // namespace laser_moving_obstacles
