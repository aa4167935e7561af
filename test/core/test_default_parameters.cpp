#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <type_traits>
#include <map>
#include <set>
#include <string>

#include "laser_moving_obstacles/core/detector_params_file.h"

using namespace laser_moving_obstacles;

// config/default.yaml is what users read and launch files load: it must say what the code does.
TEST(DefaultParameters, ConfigFileMatchesTheCodesDefaults) {
  const std::string path = std::string(LMO_SOURCE_DIR) + "/config/default.yaml";
  DetectorParams from_file;
  const ParamsFileResult result = loadDetectorParamsFile(path, from_file);
  ASSERT_TRUE(result.error.empty()) << result.error;
  const std::set<std::string>& node_settings = nodeSettingNames();
  for (const std::string& key : result.unknown_keys) {
    EXPECT_TRUE(node_settings.count(key)) << "config/default.yaml sets unknown parameter " << key;
  }

  std::map<std::string, double> file_values, code_values;
  auto collect = [](std::map<std::string, double>& into) {
    return [&into](const char* name, auto& field) { into[name] = static_cast<double>(field); };
  };
  forEachParameter(from_file, collect(file_values));
  DetectorParams defaults;
  forEachParameter(defaults, collect(code_values));
  ASSERT_EQ(file_values.size(), code_values.size());
  for (const auto& [name, code_value] : code_values) {
    // Angles are written in the file with 9 decimals: a rounder value changes the runs (a scan
    // near a segmentation threshold breaks up differently, and tracks follow).
    EXPECT_NEAR(file_values[name], code_value, 1e-9 * std::max(1.0, std::fabs(code_value))) << name;
  }
}

// The C++ structs' defaults are what config/parameter_table.yaml says, and its rows are the
// fields forEachParameter() visits, in its order and of its kind.
TEST(DefaultParameters, TheCodesDefaultsAreTheTables) {
  DetectorParams defaults;
  std::size_t index = 0;
  forEachParameter(defaults, [&index](const char* name, const auto& field) {
    using Field = std::decay_t<decltype(field)>;
    ASSERT_LT(index, std::size(kDetectorParameterSpecs));
    const ParameterSpec& spec = kDetectorParameterSpecs[index++];
    EXPECT_STREQ(name, spec.name);
    const ParameterType kind = std::is_same_v<Field, bool>          ? ParameterType::Bool
                               : std::is_floating_point_v<Field> ? ParameterType::Double
                                                                 : ParameterType::Int;
    EXPECT_EQ(static_cast<int>(kind), static_cast<int>(spec.type)) << name;
    EXPECT_NEAR(static_cast<double>(field), spec.default_value, 1e-12 * std::max(1.0, std::fabs(spec.default_value)))
        << name;
  });
  EXPECT_EQ(index, std::size(kDetectorParameterSpecs));
  EXPECT_EQ(describeDetectorParamsProblem(defaults), "");
}

// Every number just outside its range is refused, naming the parameter and the range.
TEST(DefaultParameters, EveryValueOutsideItsRangeIsRefusedNamingIt) {
  for (std::size_t i = 0; i < std::size(kDetectorParameterSpecs); ++i) {
    const ParameterSpec& spec = kDetectorParameterSpecs[i];
    if (spec.type == ParameterType::Bool) continue;
    for (const ParameterBound* bound : {&spec.lower, &spec.upper}) {
      if (bound->parameter >= 0 || !std::isfinite(bound->value)) continue;
      const bool below = bound == &spec.lower;
      // Just beyond a closed bound (by an integer's step or a relative 1e-6), or on an open one.
      const double step = spec.type == ParameterType::Int ? 1.0 : 1e-6 * std::max(1.0, std::fabs(bound->value));
      const double outside = bound->inclusive ? bound->value + (below ? -step : step) : bound->value;
      if (spec.type == ParameterType::Int && outside < 0.0) continue;  // unsigned fields cannot hold it
      DetectorParams params;
      std::size_t index = 0;
      forEachParameter(params, [&](const char*, auto& field) {
        if (index++ == i) field = static_cast<std::decay_t<decltype(field)>>(outside);
      });
      const std::string problem = describeDetectorParamsProblem(params);
      EXPECT_EQ(problem.rfind(std::string(spec.name) + " = ", 0), 0u) << spec.name << " = " << outside << ": " << problem;
      EXPECT_NE(problem.find(spec.range_text), std::string::npos) << problem;
    }
  }
}

// A range naming another parameter is checked against that parameter's value, and says it.
TEST(DefaultParameters, ARangeNamingAnotherParameterSaysItsValue) {
  DetectorParams params;
  params.perception.significant_points.min_corner_angle = 2.0;
  params.perception.significant_points.max_corner_angle = 1.5;
  EXPECT_EQ(describeDetectorParamsProblem(params),
            "corner_max_angle = 1.5: must be in [corner_min_angle, pi] rad (corner_min_angle = 2)");
  params.perception.significant_points.max_corner_angle = 2.0;
  EXPECT_EQ(describeDetectorParamsProblem(params), "");
  params.detection.odometry.min_goodness = std::nan("");
  EXPECT_EQ(describeDetectorParamsProblem(params).rfind("odometry_min_goodness = nan: must be in [0, 1]", 0), 0u);
}

TEST(DefaultParameters, BrokenFilesAreReportedWithTheirPath) {
  DetectorParams params;
  const ParamsFileResult missing = loadDetectorParamsFile("/nonexistent/params.yaml", params);
  EXPECT_NE(missing.error.find("/nonexistent/params.yaml"), std::string::npos);
}

namespace {

/// Reads `text` as a parameter file; returns the error.
std::string errorOf(const std::string& text, DetectorParams& params) {
  const std::string path = ::testing::TempDir() + "/lmo_params_test.yaml";
  std::FILE* file = std::fopen(path.c_str(), "wb");
  std::fwrite(text.data(), 1, text.size(), file);
  std::fclose(file);
  return loadDetectorParamsFile(path, params).error;
}

}  // namespace

TEST(DefaultParameters, AValueOfTheWrongKindIsRefusedWithItsLineAndName) {
  DetectorParams params;
  const std::map<std::string, std::string> cases = {
      {"# comment\nmin_range: [1, 2]\n", ":2: min_range: expected a single value"},
      {"min_range: .inf\n", ":1: min_range: expected a finite number"},
      {"min_range: abc\n", ":1: min_range: expected a number, not 'abc'"},
      {"learn_body_mask: 7\n", ":1: learn_body_mask: expected true or false, not '7'"},
      {"icp_max_iterations: 4294967297\n", ":1: icp_max_iterations: '4294967297' is out of range"},
      {"icp_max_iterations: -1\n", ":1: icp_max_iterations: '-1' is out of range"},
      {"max_gap_beams: 3.5\n", ":1: max_gap_beams: expected an integer, not '3.5'"},
      {"min_range: 0.1\nmin_range: 0.2\n", ":2: min_range is set twice (first on line 1)"},
      {std::string("min_range: 0.1\0\n", 16), "not a text file"},
      {"- 1\n- 2\n", "not a map of parameter names to values"},
      // MRPT's parser recursed into a stack overflow, and read a file up to a syntax error as if whole.
      {"min_range: " + std::string(40000, '[') + std::string(40000, ']') + "\n", "nested more than 64 levels deep"},
      {"min_range: 0.1\nmax_gap_beams: [3\nmin_object_beams: 2\n", ":4: not valid YAML: flow sequence without"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string error = errorOf(text, params);
    EXPECT_NE(error.find(expected), std::string::npos) << text << " gave: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
  // Values as written in config/default.yaml's style are read, quoted or not, comments aside.
  EXPECT_EQ(errorOf("min_range: 0.25   # m\nlearn_body_mask: false\nmax_gap_beams: \"4\"\n", params), "");
  EXPECT_DOUBLE_EQ(params.perception.min_range, 0.25);
  EXPECT_FALSE(params.perception.body_mask.learn);
  EXPECT_EQ(params.perception.segmentation.max_gap_beams, 4);
}
