#include "laser_moving_obstacles/core/detector_params.h"

#include <array>
#include <iterator>
#include <sstream>

namespace laser_moving_obstacles {

namespace {

constexpr std::size_t kParameterCount = std::size(kDetectorParameterSpecs);

using ParameterValues = std::array<double, kParameterCount>;

double boundValue(const ParameterBound& bound, const ParameterValues& values) {
  return bound.parameter >= 0 ? values[static_cast<std::size_t>(bound.parameter)] : bound.value;
}

bool withinRange(const ParameterSpec& spec, double value, const ParameterValues& values) {
  if (spec.type == ParameterType::Bool || spec.type == ParameterType::String) return true;
  return withinBounds(spec, value, boundValue(spec.lower, values), boundValue(spec.upper, values));
}

/// "name = value: must be in RANGE UNIT", with the values of the parameters the range names.
std::string rangeProblem(const ParameterSpec& spec, double value, const ParameterValues& values) {
  std::ostringstream text;
  text << spec.name << " = " << value << ": must be in " << spec.range_text;
  if (spec.unit != std::string("-")) text << ' ' << spec.unit;
  for (const ParameterBound* bound : {&spec.lower, &spec.upper}) {
    if (bound->parameter < 0) continue;
    const auto index = static_cast<std::size_t>(bound->parameter);
    text << " (" << kDetectorParameterSpecs[index].name << " = " << values[index] << ")";
  }
  return text.str();
}

}  // namespace

std::string describeDetectorParamsProblem(const DetectorParams& params) {
  ParameterValues values{};
  std::size_t index = 0;
  DetectorParams visited = params;  // forEachParameter() may write back (paper_mode)
  forEachParameter(visited, [&](const char*, const auto& field) { values[index++] = static_cast<double>(field); });
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    if (!withinRange(kDetectorParameterSpecs[i], values[i], values))
      return rangeProblem(kDetectorParameterSpecs[i], values[i], values);
  }
  return "";
}

}  // namespace laser_moving_obstacles
