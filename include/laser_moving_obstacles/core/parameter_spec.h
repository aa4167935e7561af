#pragma once

#include <limits>

namespace laser_moving_obstacles {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class ParameterType { Double, Int, Bool, String };

/// One end of a parameter's valid range: a number, or the value of another parameter.
struct ParameterBound {
  double value;    ///< the bound, unless `parameter` names one
  int parameter;   ///< index in kDetectorParameterSpecs of the parameter whose value it is, or -1
  bool inclusive;  ///< whether the bound itself is valid
};

/// A row of config/parameter_table.yaml (detector_parameter_table.h holds them all).
struct ParameterSpec {
  const char* name;
  const char* group;
  ParameterType type;
  const char* unit;
  double default_value;      ///< bools as 0 or 1; 0 for strings
  const char* default_text;  ///< as the table writes it (an angle as 'N deg')
  ParameterBound lower;
  ParameterBound upper;
  const char* range_text;    ///< the valid range as the table writes it, e.g. "(0, pi/2]"
  const char* meaning;
};

/// Whether a finite value lies between low and high, each end open or closed as the spec says
/// (low and high: the spec's bounds, those naming a parameter resolved to its value).
inline bool withinBounds(const ParameterSpec& spec, double value, double low, double high) {
  if (!(value - value == 0.0)) return false;  // NaN or infinite
  return (spec.lower.inclusive ? value >= low : value > low) && (spec.upper.inclusive ? value <= high : value < high);
}

}  // namespace laser_moving_obstacles
